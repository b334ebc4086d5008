# Paper-like clutter scene top_06 (experiment 3, TOP pregrasp): a Spam can, a soap box, a tea tin, a slim soda can and an eraser.
# 5 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   spam_can: 340 g rectangular can of Spam
#   soap_box: small soap box
#   tea_tin: tin tea can
#   slim_soda_can: the smaller (slim 8.4 oz) soda can
#   eraser: white-board eraser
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
    xyz: [0.599739, -0.000633, 0.7925]
    rpy: [0.0, 0.0, 2.214377]
- name: soap_box
  shape: box
  size: [0.09, 0.06, 0.035]
  mass: 0.12
  colour: [0.3, 0.5, 0.9]
  pose:
    xyz: [0.651876, 0.047548, 0.7675]
    rpy: [0.0, 0.0, -0.985041]
- name: tea_tin
  shape: cylinder
  size: {diameter: 0.075, height: 0.11}
  mass: 0.2
  colour: [0.4, 0.6, 0.3]
  pose:
    xyz: [0.540451, -0.044435, 0.805]
    rpy: [0.0, 0.0, -2.272834]
- name: slim_soda_can
  shape: cylinder
  size: {diameter: 0.053, height: 0.134}
  mass: 0.26
  colour: [0.2, 0.6, 0.8]
  pose:
    xyz: [0.554992, 0.069124, 0.817]
    rpy: [0.0, 0.0, -2.31327]
- name: eraser
  shape: box
  size: [0.13, 0.05, 0.03]
  mass: 0.05
  colour: [0.2, 0.2, 0.2]
  pose:
    xyz: [0.656268, -0.065414, 0.765]
    rpy: [0.0, 0.0, -2.525988]
