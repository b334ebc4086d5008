# Generated: generate_scene pile 107 7 (household objects of the paper's list,
# 7 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: soda_can_0
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.7253206372261047, 0.10066573321819305, 0.7829933762550354], rpy: [1.57062287335471, -2.458954098880416, 2.2144278637092496]}
  - name: foam_ball_1
    shape: sphere
    size: {diameter: 0.04}
    mass: 0.01
    friction: 0.6
    colour: [0.9, 0.9, 0.2]
    pose: {xyz: [0.4252559244632721, 0.03874897584319115, 0.7699999213218689], rpy: [1.5139992779406821, 0.2535854209613251, 1.4882926626297732]}
  - name: duct_tape_2
    shape: cylinder
    size: {diameter: 0.12, height: 0.05, inner_diameter: 0.076}
    mass: 0.3
    friction: 0.6
    colour: [0.6, 0.6, 0.6]
    pose: {xyz: [0.6436653733253479, -0.03791443631052971, 0.7749999761581421], rpy: [-2.0554623868567033e-06, 2.2125791734294474e-07, 1.7468412297163198]}
  - name: tea_box_3
    shape: box
    size: [0.16, 0.075, 0.13]
    mass: 0.25
    friction: 0.6
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.5655009746551514, 0.10086577385663986, 0.8299975991249084], rpy: [0.04131989762890283, 1.5708521626716092, 0.899775172534484]}
  - name: spam_can_4
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.5488771200180054, -0.22353267669677734, 0.7799999117851257], rpy: [-1.5707969894719214, -8.758803254642039e-08, 1.1226037768845605]}
  - name: soup_can_5
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.5370644330978394, -0.10459908843040466, 0.7825205326080322], rpy: [1.5703203758616382, 2.075545733449696, 0.16917306838662505]}
  - name: juice_bottle_6
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.5859153866767883, 0.12878422439098358, 0.9324963688850403], rpy: [-1.5708246780650503, -3.1415579466811603, 1.5507997570909897]}
