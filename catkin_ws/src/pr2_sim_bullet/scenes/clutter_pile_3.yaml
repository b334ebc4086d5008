# Generated: generate_scene pile 103 3 (household objects of the paper's list,
# 3 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
settle_time: 1
objects:
  - name: bandaid_box_0
    shape: box
    size: [0.095, 0.08, 0.035]
    mass: 0.06
    friction: 0.6
    colour: [0.9, 0.9, 0.9]
    pose: {xyz: [0.7332262992858887, 0.11945383995771408, 0.7675000429153442], rpy: [-3.1415875533469557, 3.1415905184872517, 1.6475145340502406]}
  - name: juice_bottle_1
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.6156598329544067, 0.04038738086819649, 0.7724999785423279], rpy: [-1.5707963600622665, 1.3615050976228665e-06, 0.7189440685511321]}
  - name: soda_can_2
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.7868639826774597, -0.0989203006029129, 0.7830818891525269], rpy: [1.5702302027167876, 2.758948909250011, 2.538552664347529]}
