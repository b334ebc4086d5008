# Generated: generate_scene pile 105 5 (household objects of the paper's list,
# 5 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
settle_time: 1
objects:
  - name: soup_can_0
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.5985894203186035, -0.02227938361465931, 0.782646119594574], rpy: [1.5699955105693681, -0.18006161968381834, 2.311389575517285]}
  - name: soap_box_1
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    friction: 0.6
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.7088579535484314, 0.0518336296081543, 0.7674999237060547], rpy: [-1.2853896202321868e-06, -2.3800802567317182e-07, 2.6132756911524706]}
  - name: soap_box_2
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    friction: 0.6
    colour: [0.3, 0.5, 0.9]
    pose: {xyz: [0.6643019914627075, -0.093348428606987, 0.7674999237060547], rpy: [5.950705539979859e-07, -1.6807578982281608e-06, 1.17442561524511]}
  - name: vitamin_bottle_3
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    colour: [0.95, 0.95, 0.8]
    pose: {xyz: [0.4585401117801666, -0.08806590735912323, 0.7749999165534973], rpy: [-1.5707954099947201, 0.8835762596212782, 1.2805187515427976]}
  - name: vitamin_bottle_4
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    colour: [0.95, 0.95, 0.8]
    pose: {xyz: [0.5733189582824707, 0.1426384598016739, 0.7751146554946899], rpy: [1.5709611942591275, -1.7689221967474027, 0.77114222297894]}
