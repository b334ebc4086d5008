# Stereo near limit: a 6 x 6 x 21.9 cm box whose top face the gripper camera (home pose) sees about 10 cm away.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.3
objects:
  - name: box
    shape: box
    size: [0.06, 0.06, 0.219]
    mass: 0.5
    friction: 0.8
    colour: [0.7, 0.6, 0.3]
    pose: {xyz: [0.665, 0.015, 0.8595]}
