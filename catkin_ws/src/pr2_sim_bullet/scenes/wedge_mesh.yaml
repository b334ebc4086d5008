# A mesh object (OBJ, collides as its convex hull) beside the soup can.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: wedge
    shape: mesh
    file: meshes/wedge.obj     # relative to this file
    mass: 0.15
    colour: [0.3, 0.6, 0.3]
    pose: {xyz: [0.55, -0.08, 0.771], rpy: [0, 0, 0.5]}
  - name: soup_can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.6, 0.06, 0.801]}
