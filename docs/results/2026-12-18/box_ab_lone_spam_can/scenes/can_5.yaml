# A lying spam can alone (box grasp test, 2026-12-18).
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
    pose: {xyz: [0.5557, 0.0204, 0.78], rpy: [1.5707963, 0, 2.8130]}
