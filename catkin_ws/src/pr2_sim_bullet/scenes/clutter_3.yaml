# A small clutter scene of paper-like household objects (dimensions approximate where the paper gives none).
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 1.0
objects:
  - name: juice_bottle      # 450 mL rectangular juice bottle
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.58, -0.08, 0.846], rpy: [0.0, 0.0, 0.3]}
  - name: soap_box
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.64, 0.05, 0.7676], rpy: [0.0, 0.0, -0.4]}
  - name: foam_ball         # the paper's 4 cm foam ball
    shape: sphere
    size: {diameter: 0.04}
    mass: 0.01
    friction: 0.9
    colour: [0.9, 0.9, 0.2]
    pose: {xyz: [0.52, 0.08, 0.771]}
