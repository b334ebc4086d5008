# Generated: generate_scene pile 107 7 (household objects of the paper's list,
# 7 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
settle_time: 1
objects:
  - name: soda_can_0
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.7393801808357239, 0.06429142504930496, 0.7829945683479309], rpy: [1.570709519894635, 2.848622938969715, 2.0871899195482833]}
  - name: foam_ball_1
    shape: sphere
    size: {diameter: 0.04}
    mass: 0.01
    friction: 0.6
    colour: [0.9, 0.9, 0.2]
    pose: {xyz: [0.4312650263309479, -0.23725078999996185, 0.7700000405311584], rpy: [2.1664713460722442, -0.11370320043292098, 0.680635724347085]}
  - name: duct_tape_2
    shape: cylinder
    size: {diameter: 0.12, height: 0.05}
    mass: 0.3
    friction: 0.6
    colour: [0.6, 0.6, 0.6]
    pose: {xyz: [0.582885205745697, -0.16751772165298462, 0.8100000619888306], rpy: [-1.5708032809313837, 0.8834877298074352, 0.6347854798541342]}
  - name: tea_box_3
    shape: box
    size: [0.16, 0.075, 0.13]
    mass: 0.25
    friction: 0.6
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.6778705716133118, -0.030294599011540413, 0.8149998188018799], rpy: [-5.419790539371549e-06, -9.794273007516221e-07, 3.0885835048602996]}
  - name: spam_can_4
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.4453250467777252, 0.010624347254633904, 0.7799999117851257], rpy: [-1.5707961942479756, 3.1415926417765645, 1.3722774937410507]}
  - name: soup_can_5
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.5410257577896118, 0.12872077524662018, 0.7823947668075562], rpy: [-1.63767343893452, -1.5898793584864068, 2.6523447194476613]}
  - name: juice_bottle_6
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.6634693145751953, 0.11554525792598724, 0.7824994921684265], rpy: [1.3639720892508767, -1.5708202550804615, 2.5465883705658694]}
