# Paper-like clutter scene top_04 (experiment 3, TOP pregrasp): office and kitchen: soda can, band-aid box, stapler, tape measure, soup can.
# 5 objects, resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   soda_can: 12 oz soda can
#   bandaid_box: band-aid box
#   stapler: stapler
#   tape_measure: tape measure
#   soup_can: the paper's 305 g soup can
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: soda_can
  shape: cylinder
  size: {diameter: 0.066, height: 0.122}
  mass: 0.37
  colour: [0.7, 0.1, 0.1]
  pose:
    xyz: [0.599535, 0.001147, 0.811]
    rpy: [0.0, 0.0, -1.371385]
- name: bandaid_box
  shape: box
  size: [0.095, 0.08, 0.035]
  mass: 0.06
  colour: [0.9, 0.9, 0.9]
  pose:
    xyz: [0.626247, -0.075146, 0.7675]
    rpy: [0.0, 0.0, -2.696754]
- name: stapler
  shape: box
  size: [0.15, 0.04, 0.055]
  mass: 0.25
  colour: [0.15, 0.15, 0.15]
  pose:
    xyz: [0.638633, 0.048167, 0.7775]
    rpy: [0.0, 0.0, -0.825989]
- name: tape_measure
  shape: box
  size: [0.07, 0.04, 0.07]
  mass: 0.2
  colour: [0.95, 0.8, 0.1]
  pose:
    xyz: [0.547209, 0.02974, 0.785]
    rpy: [0.0, 0.0, -2.021048]
- name: soup_can
  shape: cylinder
  size: {diameter: 0.065, height: 0.1}
  mass: 0.305
  colour: [0.8, 0.15, 0.1]
  pose:
    xyz: [0.527827, -0.043295, 0.8]
    rpy: [0.0, 0.0, 0.71443]
