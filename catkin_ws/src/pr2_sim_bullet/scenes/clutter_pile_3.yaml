# Generated: generate_scene pile 103 3 (household objects of the paper's list,
# 3 placed).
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
    pose: {xyz: [0.7262216806411743, 0.10662658512592316, 0.7674993276596069], rpy: [3.1415912282939558, 3.141570519002242, 1.5008733909477978]}
  - name: juice_bottle_1
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.6373721957206726, 0.017662493512034416, 0.7724999189376831], rpy: [-1.5707968315083205, 2.156109524145827e-06, 0.6575186332199333]}
  - name: soda_can_2
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.5777600407600403, -0.1903758943080902, 0.7830802202224731], rpy: [-1.5707590740232305, -2.2271114991749026, 0.5404063747333967]}
