# Paper-like clutter scene side_04 (experiment 3, SIDE pregrasp): two juice bottles side by side (the paper's flat side-view cloud), creamer, a slim soda can, shampoo.
# 5 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   juice_bottle_0: 450 mL rectangular juice bottle
#   juice_bottle_1: 450 mL rectangular juice bottle
#   creamer_bottle: bottle of creamer
#   slim_soda_can: the smaller (slim 8.4 oz) soda can
#   shampoo_flat: shampoo bottle, flat
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: juice_bottle_0
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.601827, -0.000553, 0.845]
    rpy: [0.0, 0.0, -0.082531]
- name: juice_bottle_1
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.600146, 0.054389, 0.845]
    rpy: [0.0, 0.0, -0.036879]
- name: creamer_bottle
  shape: cylinder
  size: {diameter: 0.075, height: 0.15}
  mass: 0.45
  colour: [0.95, 0.9, 0.75]
  pose:
    xyz: [0.592518, -0.066248, 0.825]
    rpy: [0.0, 0.0, 0.164215]
- name: slim_soda_can
  shape: cylinder
  size: {diameter: 0.053, height: 0.134}
  mass: 0.26
  colour: [0.2, 0.6, 0.8]
  pose:
    xyz: [0.535811, 0.00509, 0.817]
    rpy: [0.0, 0.0, -0.262652]
- name: shampoo_flat
  shape: box
  size: [0.07, 0.04, 0.18]
  mass: 0.35
  colour: [0.6, 0.2, 0.6]
  pose:
    xyz: [0.675958, -0.004171, 0.84]
    rpy: [0.0, 0.0, -0.104016]
