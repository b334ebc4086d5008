# Generated: generate_scene packed 108 8 (household objects of the paper's list,
# 8 placed).
table: {height: 0.75, centre: [0.6, 0], size: [1.2, 0.8], friction: 1}
bin: {centre: [0.6, -0.65], size: [0.36, 0.36], rim_height: 0.55, depth: 0.25}
settle_time: 1
objects:
  - name: juice_bottle_0
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.5183771690212391, -0.062220551401799426, 0.845], rpy: [3.141592653589793, -3.141592653589793, 0.2092727922034432]}
  - name: vitamin_bottle_1
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    colour: [0.95, 0.95, 0.8]
    pose: {xyz: [0.7346118916073776, 0.10912189470707384, 0.795], rpy: [3.141592653589793, -3.141592653589793, 1.6345544251210586]}
  - name: soup_can_2
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.6630944573877999, 0.04026856430963191, 0.8], rpy: [3.141592653589793, -3.141592653589793, 2.6108718081560838]}
  - name: tea_box_3
    shape: box
    size: [0.16, 0.075, 0.13]
    mass: 0.25
    friction: 0.6
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.6828536340808582, -0.12727683582718244, 0.815], rpy: [0, -0, 0.7336313766355769]}
  - name: spam_can_4
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.5054405371237805, 0.12677944665200797, 0.7925], rpy: [0, -0, 0.41933258149894836]}
  - name: spam_can_5
    shape: box
    size: [0.1, 0.06, 0.085]
    mass: 0.34
    friction: 0.6
    colour: [0.2, 0.3, 0.7]
    pose: {xyz: [0.43616838829642823, -0.1669402275781114, 0.7925], rpy: [3.141592653589793, -3.141592653589793, 2.506653712964345]}
  - name: soda_can_6
    shape: cylinder
    size: {diameter: 0.066, height: 0.122}
    mass: 0.37
    friction: 0.6
    colour: [0.7, 0.1, 0.1]
    pose: {xyz: [0.7744904779034143, 0.053854197828717615, 0.8109999999999999], rpy: [3.141592653589793, -3.141592653589793, 2.3592186176690624]}
  - name: juice_bottle_7
    shape: box
    size: [0.065, 0.045, 0.19]
    mass: 0.5
    friction: 0.6
    colour: [0.9, 0.55, 0.1]
    pose: {xyz: [0.43002358561528, -0.06036309090832004, 0.845], rpy: [3.141592653589793, -3.141592653589793, 1.8339777615354842]}
