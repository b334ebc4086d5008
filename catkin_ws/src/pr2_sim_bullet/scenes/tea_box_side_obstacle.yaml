# Paper figure 7: the upright tea box with a soup can in front of it, which the head camera would not see.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: tea_box
    shape: box
    size: [0.13, 0.075, 0.16]
    mass: 0.25
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.64, 0.0, 0.83]}
  - name: soup_can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.52, -0.05, 0.80]}
