# Paper-like clutter scene side_07 (experiment 3, SIDE pregrasp): the tea box among tall bottles and a slim soda can.
# 6 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   tea_box: large box of tea bags
#   shampoo_flat: shampoo bottle, flat
#   rubbing_alcohol: bottle of rubbing alcohol
#   creamer_bottle: bottle of creamer
#   shaving_cream: tall can of shaving cream
#   slim_soda_can: the smaller (slim 8.4 oz) soda can
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: tea_box
  shape: box
  size: [0.16, 0.075, 0.13]
  mass: 0.25
  colour: [0.85, 0.7, 0.4]
  pose:
    xyz: [0.599906, 0.000952, 0.815]
    rpy: [0.0, 0.0, 0.344857]
- name: shampoo_flat
  shape: box
  size: [0.07, 0.04, 0.18]
  mass: 0.35
  colour: [0.6, 0.2, 0.6]
  pose:
    xyz: [0.575989, 0.06305, 0.84]
    rpy: [0.0, 0.0, 0.296499]
- name: rubbing_alcohol
  shape: cylinder
  size: {diameter: 0.07, height: 0.19}
  mass: 0.48
  colour: [0.3, 0.5, 0.9]
  pose:
    xyz: [0.628959, -0.072715, 0.845]
    rpy: [0.0, 0.0, -0.062057]
- name: creamer_bottle
  shape: cylinder
  size: {diameter: 0.075, height: 0.15}
  mass: 0.45
  colour: [0.95, 0.9, 0.75]
  pose:
    xyz: [0.555072, -0.104166, 0.825]
    rpy: [0.0, 0.0, -0.06795]
- name: shaving_cream
  shape: cylinder
  size: {diameter: 0.066, height: 0.19}
  mass: 0.33
  colour: [0.6, 0.7, 0.8]
  pose:
    xyz: [0.643697, 0.099034, 0.845]
    rpy: [0.0, 0.0, 0.121186]
- name: slim_soda_can
  shape: cylinder
  size: {diameter: 0.053, height: 0.134}
  mass: 0.26
  colour: [0.2, 0.6, 0.8]
  pose:
    xyz: [0.690562, -0.04233, 0.817]
    rpy: [0.0, 0.0, 0.011093]
