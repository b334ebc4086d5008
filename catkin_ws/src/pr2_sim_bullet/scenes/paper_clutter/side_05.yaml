# Paper-like clutter scene side_05 (experiment 3, SIDE pregrasp): bottles and boxes as on a counter (cf. figure 8(f)).
# 6 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   shampoo_oval: shampoo bottle, oval-ish
#   cereal_box: small box of cereal
#   soda_can: 12 oz soda can
#   spam_can: 340 g rectangular can of Spam
#   juice_bottle: 450 mL rectangular juice bottle
#   vitamin_bottle: small bottle of vitamins
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: shampoo_oval
  shape: box
  size: [0.08, 0.05, 0.16]
  mass: 0.3
  colour: [0.9, 0.5, 0.6]
  pose:
    xyz: [0.600791, -0.001132, 0.83]
    rpy: [0.0, 0.0, -0.061554]
- name: cereal_box
  shape: box
  size: [0.14, 0.05, 0.2]
  mass: 0.3
  colour: [0.9, 0.8, 0.2]
  pose:
    xyz: [0.60733, 0.05758, 0.85]
    rpy: [0.0, 0.0, 0.002742]
- name: soda_can
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.599877, -0.065424, 0.811]
    rpy: [0.0, 0.0, -0.246341]
- name: spam_can
  shape: box
  size: [0.1, 0.06, 0.085]
  mass: 0.34
  colour: [0.2, 0.3, 0.7]
  pose:
    xyz: [0.502356, -0.00879, 0.7925]
    rpy: [0.0, 0.0, -0.014716]
- name: juice_bottle
  shape: box
  size: [0.065, 0.045, 0.19]
  mass: 0.5
  colour: [0.9, 0.55, 0.1]
  pose:
    xyz: [0.681847, -0.002115, 0.845]
    rpy: [0.0, 0.0, -0.051448]
- name: vitamin_bottle
  shape: cylinder
  size: {diameter: 0.05, height: 0.09}
  mass: 0.15
  colour: [0.95, 0.95, 0.8]
  pose:
    xyz: [0.66458, -0.055311, 0.795]
    rpy: [0.0, 0.0, -0.066407]
