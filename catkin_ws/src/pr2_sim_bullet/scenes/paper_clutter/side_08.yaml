# Paper-like clutter scene side_08 (experiment 3, SIDE pregrasp): a cereal box and a soda can.
# 2 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   cereal_box: small box of cereal
#   soda_can: 12 oz soda can
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: cereal_box
  shape: box
  size: [0.14, 0.05, 0.2]
  mass: 0.3
  colour: [0.9, 0.8, 0.2]
  pose:
    xyz: [0.598694, 0.001253, 0.85]
    rpy: [0.0, 0.0, 0.048106]
- name: soda_can
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.592566, -0.063542, 0.811]
    rpy: [0.0, 0.0, -0.005943]
