# Paper-like clutter scene side_03 (experiment 3, SIDE pregrasp): the upright tea box with a detergent bottle, vitamins and shaving cream.
# 4 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   tea_box: large box of tea bags
#   detergent_bottle: 590 mL detergent bottle
#   vitamin_bottle: small bottle of vitamins
#   shaving_cream: tall can of shaving cream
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
    xyz: [0.597078, -2.5e-05, 0.815]
    rpy: [0.0, 0.0, -0.218411]
- name: detergent_bottle
  shape: box
  size: [0.1, 0.06, 0.21]
  mass: 0.7
  colour: [0.1, 0.4, 0.8]
  pose:
    xyz: [0.600445, 0.078095, 0.855]
    rpy: [0.0, 0.0, -0.182262]
- name: vitamin_bottle
  shape: cylinder
  size: {diameter: 0.05, height: 0.09}
  mass: 0.15
  colour: [0.95, 0.95, 0.8]
  pose:
    xyz: [0.585391, -0.068241, 0.795]
    rpy: [0.0, 0.0, 0.147582]
- name: shaving_cream
  shape: cylinder
  size: {diameter: 0.066, height: 0.19}
  mass: 0.33
  colour: [0.6, 0.7, 0.8]
  pose:
    xyz: [0.64644, -0.091241, 0.845]
    rpy: [0.0, 0.0, 0.121911]
