# Paper-like clutter scene top_01 (experiment 3, TOP pregrasp): the soup can, a soap box and the foam ball.
# 3 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   soup_can: the paper's 305 g soup can
#   soap_box: small soap box
#   foam_ball: the paper's 4 cm foam ball
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: soup_can
  shape: cylinder
  size: {diameter: 0.065, height: 0.1}
  mass: 0.305
  colour: [0.8, 0.15, 0.1]
  pose:
    xyz: [0.600595, 0.000321, 0.8]
    rpy: [0.0, 0.0, 2.012001]
- name: soap_box
  shape: box
  size: [0.09, 0.06, 0.035]
  mass: 0.12
  colour: [0.3, 0.5, 0.9]
  pose:
    xyz: [0.58179, -0.06572, 0.7675]
    rpy: [0.0, 0.0, 2.855442]
- name: foam_ball
  shape: sphere
  size: {diameter: 0.04}
  mass: 0.01
  colour: [0.9, 0.9, 0.2]
  pose:
    xyz: [0.541895, 0.00651, 0.77]
    rpy: [0.0, 0.0, 0.221251]
  friction: 0.9
