# A light box standing upright (a small, almost empty tea box: 8 x 4.5 x 12 cm, 50 g) on the table below the top
# pregrasp. Tall and light, it tips over when a finger lands on it or pushes it high.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: light_box
    shape: box
    size: [0.08, 0.045, 0.12]
    mass: 0.05
    friction: 0.5
    colour: [0.3, 0.6, 0.35]
    pose: {xyz: [0.6, 0.0, 0.81]}
