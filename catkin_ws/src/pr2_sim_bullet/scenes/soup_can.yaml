# Paper experiment 1: the 305 g soup can (10 cm tall, 6.5 cm diameter) on the table below the top pregrasp.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: soup_can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.6, 0.0, 0.80]}
