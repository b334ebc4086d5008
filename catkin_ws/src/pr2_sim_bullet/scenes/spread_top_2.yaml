# Two objects 20-25 cm from the workspace centre, beyond the reach of the fixed top pregrasp's global search
# (about 11 cm): the scene of the AUTO-pregrasp rostest (pick_executive). One is low (3.5 cm), which the fixed
# pregrasp's search, starting with the fingertips 8 cm above the table, cannot reach either.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: soup_can          # the paper's 305 g soup can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    friction: 0.6
    colour: [0.8, 0.15, 0.1]
    pose: {xyz: [0.74, 0.17, 0.80]}
  - name: soap_box          # a bar of soap in its box, lying flat
    shape: box
    size: [0.09, 0.06, 0.035]
    mass: 0.12
    colour: [0.9, 0.85, 0.3]
    pose: {xyz: [0.48, -0.19, 0.7675], rpy: [0.0, 0.0, 0.6]}
