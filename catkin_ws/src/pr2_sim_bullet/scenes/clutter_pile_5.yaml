# Generated: generate_scene pile 105 5 (household objects of the paper's list,
# 5 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: soup_can_0
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.6130303740501404, -0.021916987374424934, 0.7824980616569519], rpy: [1.570016226366451, -0.09839499338259229, 2.452953870043578]}
  - name: soap_box_1
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    friction: 0.6
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.6727486848831177, 0.048057738691568375, 0.7674998044967651], rpy: [-1.3522227465266407e-06, 5.69311799199869e-06, 2.5804203894476876]}
  - name: soap_box_2
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    friction: 0.6
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.6597242951393127, -0.1123092845082283, 0.7674999237060547], rpy: [1.166632491507981e-06, -6.510427820904336e-07, 1.0770448521714413]}
  - name: vitamin_bottle_3
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    colour: [0.95, 0.95, 0.8]
    pose: {xyz: [0.43709641695022583, -0.07848072052001953, 0.7749999761581421], rpy: [-1.570796005598829, 1.080095669134507, 1.2508014733479567]}
  - name: vitamin_bottle_4
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    colour: [0.95, 0.95, 0.8]
    pose: {xyz: [0.6073057651519775, 0.15283885598182678, 0.7750042676925659], rpy: [1.5713206583962989, -1.4749844051015775, 0.6103990003441205]}
