# Paper-like clutter scene top_02 (experiment 3, TOP pregrasp): a Spam can, an eraser and a vitamin bottle.
# 3 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   spam_can: 340 g rectangular can of Spam
#   eraser: white-board eraser
#   vitamin_bottle: small bottle of vitamins
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: spam_can
  shape: box
  size: [0.1, 0.06, 0.085]
  mass: 0.34
  colour: [0.2, 0.3, 0.7]
  pose:
    xyz: [0.598928, -0.000513, 0.7925]
    rpy: [0.0, 0.0, -3.088185]
- name: eraser
  shape: box
  size: [0.13, 0.05, 0.03]
  mass: 0.05
  colour: [0.2, 0.2, 0.2]
  pose:
    xyz: [0.594085, -0.065352, 0.765]
    rpy: [0.0, 0.0, 3.123836]
- name: vitamin_bottle
  shape: cylinder
  size: {diameter: 0.05, height: 0.09}
  mass: 0.15
  colour: [0.95, 0.95, 0.8]
  pose:
    xyz: [0.591444, 0.06028, 0.795]
    rpy: [0.0, 0.0, 1.434143]
