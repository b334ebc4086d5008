# Paper-like clutter scene top_03 (experiment 3, TOP pregrasp): the mug, the tea box standing, a toothpaste tube and an eraser.
# 4 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   mug: mug (objects/mug.urdf: 8 cm body, handle)
#   tea_box: large box of tea bags
#   toothpaste: toothpaste tube (as a box)
#   eraser: white-board eraser
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: mug
  shape: urdf
  file: ../objects/mug.urdf
  pose:
    xyz: [0.598839, -0.002133, 0.7975]
    rpy: [0.0, 0.0, -1.728219]
- name: tea_box
  shape: box
  size: [0.16, 0.075, 0.13]
  mass: 0.25
  colour: [0.85, 0.7, 0.4]
  pose:
    xyz: [0.572013, 0.077703, 0.815]
    rpy: [0.0, 0.0, -2.711172]
- name: toothpaste
  shape: box
  size: [0.19, 0.045, 0.035]
  mass: 0.12
  colour: [0.95, 0.95, 0.95]
  pose:
    xyz: [0.657888, -0.038501, 0.7675]
    rpy: [0.0, 0.0, 1.086718]
- name: eraser
  shape: box
  size: [0.13, 0.05, 0.03]
  mass: 0.05
  colour: [0.2, 0.2, 0.2]
  pose:
    xyz: [0.534863, -0.0626, 0.765]
    rpy: [0.0, 0.0, -1.004871]
