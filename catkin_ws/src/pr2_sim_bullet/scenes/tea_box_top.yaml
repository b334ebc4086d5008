# Paper experiment 2, top: the large tea box lying down (dimensions approximate: 16 x 7.5 x 13 cm, 250 g).
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: tea_box
    shape: box
    size: [0.16, 0.075, 0.13]
    mass: 0.25
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.6, 0.02, 0.788], rpy: [1.5707963, 0.0, 0.6]}
