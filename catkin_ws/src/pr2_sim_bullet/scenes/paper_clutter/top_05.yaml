# Paper-like clutter scene top_05 (experiment 3, TOP pregrasp): the run-stop, a tape dispenser and the foam ball.
# 3 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   runstop: PR2 run-stop (box-shaped)
#   tape_dispenser: tape dispenser (fairly heavy)
#   foam_ball: the paper's 4 cm foam ball
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: runstop
  shape: box
  size: [0.08, 0.065, 0.055]
  mass: 0.2
  colour: [0.8, 0.1, 0.1]
  pose:
    xyz: [0.602603, 0.001623, 0.7775]
    rpy: [0.0, 0.0, 0.206692]
- name: tape_dispenser
  shape: box
  size: [0.14, 0.06, 0.07]
  mass: 0.45
  colour: [0.3, 0.3, 0.35]
  pose:
    xyz: [0.581146, 0.069466, 0.785]
    rpy: [0.0, 0.0, 0.229426]
- name: foam_ball
  shape: sphere
  size: {diameter: 0.04}
  mass: 0.01
  colour: [0.9, 0.9, 0.2]
  pose:
    xyz: [0.604904, -0.057702, 0.77]
    rpy: [0.0, 0.0, 1.87026]
  friction: 0.9
