# Generated: generate_scene packed 102 2 (household objects of the paper's list,
# 2 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: spam_can_0
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.5335723162989012, -0.013089565528418057, 0.7925], rpy: [0, -0, 0.10594651062353799]}
  - name: bandaid_box_1
    shape: box
    size: [0.095, 0.08, 0.035]
    mass: 0.06
    friction: 0.6
    colour: [0.9, 0.9, 0.9]
    pose: {xyz: [0.6099203139271485, -0.11469263289995518, 0.7675], rpy: [3.141592653589793, -3.141592653589793, 1.497069490992342]}
