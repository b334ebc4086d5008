# Paper-like clutter scene side_01 (experiment 3, SIDE pregrasp): a row of a juice bottle, a soda can and a round shampoo bottle.
# 3 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   juice_bottle: 450 mL rectangular juice bottle
#   soda_can: 12 oz soda can
#   shampoo_round: shampoo bottle, round
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: juice_bottle
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.602198, -0.001866, 0.845]
    rpy: [0.0, 0.0, -0.33333]
- name: soda_can
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.615564, 0.059044, 0.811]
    rpy: [0.0, 0.0, 0.25242]
- name: shampoo_round
  shape: cylinder
  size: {diameter: 0.06, height: 0.19}
  mass: 0.4
  colour: [0.2, 0.7, 0.5]
  pose:
    xyz: [0.584222, -0.058128, 0.845]
    rpy: [0.0, 0.0, -0.16396]
