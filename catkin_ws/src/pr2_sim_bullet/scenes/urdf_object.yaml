# An object given as a URDF file (first link: geometry, mass and colour) beside a mesh object.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: mug
    shape: urdf
    file: objects/mug.urdf    # relative to this file
    pose: {xyz: [0.6, 0.05, 0.7985], rpy: [0, 0, 1.0]}
  - name: wedge
    shape: mesh
    file: meshes/wedge.obj
    mass: 0.15
    colour: [0.3, 0.6, 0.3]
    pose: {xyz: [0.55, -0.1, 0.771]}
