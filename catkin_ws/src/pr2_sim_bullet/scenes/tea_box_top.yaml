# Paper experiment 2, top: the large tea box laid down (dimensions approximate: 16 cm tall upright on a 13 x 7.5 cm
# base, 250 g), tipped over onto its narrow long side: 16 x 7.5 cm from above, 13 cm high. The paper's top trials
# (10/10, "the algorithm's ability to discriminate grasp orientation") need a side narrower than the 9 cm opening
# from above, which the box lying on its 16 x 13 cm face does not have; across its 7.5 cm only one orientation works.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: tea_box
    shape: box
    size: [0.13, 0.075, 0.16]
    mass: 0.25
    colour: [0.85, 0.7, 0.4]
    pose: {xyz: [0.6, 0.02, 0.815], rpy: [0.0, 1.5707963, 0.6]}
