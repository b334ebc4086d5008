# Paper-like clutter scene side_06 (experiment 3, SIDE pregrasp): a crowded 3 x 3 block of bottles, cans and a carton (cf. figure 8(e)).
# 9 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   juice_bottle_0: 450 mL rectangular juice bottle
#   soda_can_1: 12 oz soda can
#   juice_bottle_2: 450 mL rectangular juice bottle
#   shampoo_flat: shampoo bottle, flat
#   milk_carton: 1-quart (946 mL) milk carton
#   soup_can: the paper's 305 g soup can
#   juice_bottle_6: 450 mL rectangular juice bottle
#   vitamin_bottle: small bottle of vitamins
#   soda_can_8: 12 oz soda can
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
    xyz: [0.527269, 0.074095, 0.845]
    rpy: [0.0, 0.0, 0.087217]
- name: soda_can_1
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.52771, -0.001127, 0.811]
    rpy: [0.0, 0.0, 0.080497]
- name: juice_bottle_2
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.524008, -0.077017, 0.845]
    rpy: [0.0, 0.0, -0.045509]
- name: shampoo_flat
  shape: box
  size: [0.07, 0.04, 0.18]
  mass: 0.35
  colour: [0.6, 0.2, 0.6]
  pose:
    xyz: [0.601507, 0.072885, 0.84]
    rpy: [0.0, 0.0, 0.047776]
- name: milk_carton
  shape: box
  size: [0.07, 0.07, 0.195]
  mass: 0.98
  colour: [0.95, 0.95, 0.9]
  pose:
    xyz: [0.599108, -0.001986, 0.8475]
    rpy: [0.0, 0.0, -0.020965]
- name: soup_can
  shape: cylinder
  size: {diameter: 0.065, height: 0.1}
  mass: 0.305
  colour: [0.8, 0.15, 0.1]
  pose:
    xyz: [0.599319, -0.075238, 0.8]
    rpy: [0.0, 0.0, 0.114337]
- name: juice_bottle_6
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.677522, 0.073363, 0.845]
    rpy: [0.0, 0.0, 0.146354]
- name: vitamin_bottle
  shape: cylinder
  size: {diameter: 0.05, height: 0.09}
  mass: 0.15
  colour: [0.95, 0.95, 0.8]
  pose:
    xyz: [0.675672, 0.002758, 0.795]
    rpy: [0.0, 0.0, 0.095028]
- name: soda_can_8
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.675155, -0.076495, 0.811]
    rpy: [0.0, 0.0, 0.128823]
