# Generated: generate_scene packed 104 4 (household objects of the paper's list,
# 4 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: soda_can_0
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.5631640193295819, -0.024680958506040573, 0.8109999999999999], rpy: [0, -0, 3.1354774748882885]}
  - name: soda_can_1
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.6334093531807661, -0.1424069457407463, 0.8109999999999999], rpy: [3.141592653589793, -3.141592653589793, 2.4861764190154245]}
  - name: juice_bottle_2
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.4936380353588604, 0.12202223021770803, 0.845], rpy: [3.141592653589793, -3.141592653589793, 0.4323139547299948]}
  - name: duct_tape_3
    shape: cylinder
    size: {diameter: 0.12, height: 0.05, inner_diameter: 0.076}
    mass: 0.3
    friction: 0.6
    colour: [0.6, 0.6, 0.6]
    pose: {xyz: [0.6290593242380579, 0.08095548500605843, 0.775], rpy: [3.141592653589793, -3.141592653589793, 1.5183183289343103]}
