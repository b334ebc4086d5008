# Paper experiment 2, side: the tea box upright (16 cm tall on its 13 x 7.5 cm base), narrow side towards the
# gripper (approaching along +x), 20 deg.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: tea_box
    shape: box
    size: [0.13, 0.075, 0.16]
    mass: 0.25
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.62, 0.0, 0.83], rpy: [0.0, 0.0, 0.35]}
