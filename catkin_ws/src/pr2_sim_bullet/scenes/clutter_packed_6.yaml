# Generated: generate_scene packed 106 6 (household objects of the paper's list,
# 6 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: bandaid_box_0
    shape: box
    size: [0.095, 0.08, 0.035]
    mass: 0.06
    friction: 0.6
    colour: [0.9, 0.9, 0.9]
    pose: {xyz: [0.7664092187510567, -0.026152037614482676, 0.7675], rpy: [3.141592653589793, -3.141592653589793, 0.7817473956008083]}
  - name: soup_can_1
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.4473269787167691, -0.005349552336767788, 0.8], rpy: [3.141592653589793, -3.141592653589793, 2.3719731136187305]}
  - name: eraser_2
    shape: box
    size: [0.13, 0.05, 0.03]
    mass: 0.05
    friction: 0.6
    colour: [0.2, 0.2, 0.2]
    pose: {xyz: [0.5310421984966811, 0.07624789849315389, 0.765], rpy: [0, -0, 2.9921040139310726]}
  - name: spam_can_3
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.5661977747532362, -0.061802993546544144, 0.7925], rpy: [3.141592653589793, -3.141592653589793, 0.6031877802116377]}
  - name: tea_box_4
    shape: box
    size: [0.16, 0.075, 0.13]
    mass: 0.25
    friction: 0.6
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.44082319313165574, -0.1555178725168651, 0.815], rpy: [3.141592653589793, -3.141592653589793, 2.7331050071525276]}
  - name: duct_tape_5
    shape: cylinder
    size: {diameter: 0.12, height: 0.05, inner_diameter: 0.076}
    mass: 0.3
    friction: 0.6
    colour: [0.6, 0.6, 0.6]
    pose: {xyz: [0.720772957643758, -0.1612276659945899, 0.775], rpy: [3.141592653589793, -3.141592653589793, 0.5662519679256723]}
