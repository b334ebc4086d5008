# Three household objects low enough for the paper's top pregrasp (fingertips 18 cm above the table), all within
# 8 cm of the workspace centre: the clear_table rostest's scene.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: soup_can          # the paper's 305 g soup can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.6, -0.07, 0.80]}
  - name: tea_bag_box
    shape: box
    size: [0.07, 0.05, 0.08]
    mass: 0.1
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.65, 0.06, 0.791], rpy: [0.0, 0.0, -0.4]}
  - name: juice_carton      # 250 mL carton
    shape: box
    size: [0.06, 0.04, 0.11]
    mass: 0.27
    colour: [0.2, 0.7, 0.3]
    pose: {xyz: [0.53, 0.03, 0.806], rpy: [0.0, 0.0, 0.5]}
