# A roll of duct tape lying flat (axis vertical) at (0.6, -0.1).
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: duct_tape
    shape: cylinder
    size: {diameter: 0.12, height: 0.05, inner_diameter: 0.076}
    mass: 0.3
    colour: [0.6, 0.6, 0.6]
    pose: {xyz: [0.6, -0.1, 0.775], rpy: [0, 0, 0.092]}
