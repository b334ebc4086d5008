# Paper-like clutter scene top_07 (experiment 3, TOP pregrasp): a juice bottle lying flat and a vitamin bottle.
# 2 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   juice_bottle: 450 mL rectangular juice bottle
#   vitamin_bottle: small bottle of vitamins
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
    xyz: [0.597764, -0.001475, 0.7725]
    rpy: [1.570796, 0.0, 0.516253]
- name: vitamin_bottle
  shape: cylinder
  size: {diameter: 0.05, height: 0.09}
  mass: 0.15
  colour: [0.95, 0.95, 0.8]
  pose:
    xyz: [0.652882, 0.032861, 0.795]
    rpy: [0.0, 0.0, 0.18652]
