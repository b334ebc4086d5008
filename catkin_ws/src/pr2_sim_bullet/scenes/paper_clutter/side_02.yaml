# Paper-like clutter scene side_02 (experiment 3, SIDE pregrasp): a milk carton, rubbing alcohol, the soup can and a tea tin.
# 4 objects, upright and >= 8.5 cm tall (side grasp 6 cm above the table), resting on the table, within ~10 cm of the workspace centre (0.6, 0),
# footprints >= 6 mm apart. Sizes and masses approximate household items (the paper gives few).
#   milk_carton: 1-quart (946 mL) milk carton
#   rubbing_alcohol: bottle of rubbing alcohol
#   soup_can: the paper's 305 g soup can
#   tea_tin: tin tea can
table:
  height: 0.75
  centre: [0.6, 0.0]
  size: [1.2, 0.8]
settle_time: 1.0
objects:
- name: milk_carton
  shape: box
  size: [0.07, 0.07, 0.195]
  mass: 0.98
  colour: [0.95, 0.95, 0.9]
  pose:
    xyz: [0.598845, 0.001516, 0.8475]
    rpy: [0.0, 0.0, 0.049111]
- name: rubbing_alcohol
  shape: cylinder
  size: {diameter: 0.07, height: 0.19}
  mass: 0.48
  colour: [0.3, 0.5, 0.9]
  pose:
    xyz: [0.603389, -0.074633, 0.845]
    rpy: [0.0, 0.0, 0.211051]
- name: soup_can
  shape: cylinder
  size: {diameter: 0.065, height: 0.1}
  mass: 0.305
  colour: [0.8, 0.15, 0.1]
  pose:
    xyz: [0.67227, 0.008418, 0.8]
    rpy: [0.0, 0.0, -0.111621]
- name: tea_tin
  shape: cylinder
  size: {diameter: 0.075, height: 0.11}
  mass: 0.2
  colour: [0.4, 0.6, 0.3]
  pose:
    xyz: [0.519334, -0.004104, 0.805]
    rpy: [0.0, 0.0, -0.264947]
