# Stereo accuracy test: a 6 x 6 x 16.5 cm box standing where the gripper camera (home pose) sees its top face about
# 15 cm away (0.134-0.166 m over the face), clear of the open fingers.
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.3
objects:
  - name: box
    shape: box
    size: [0.06, 0.06, 0.165]
    mass: 0.4
    friction: 0.8
    colour: [0.7, 0.6, 0.3]
    pose: {xyz: [0.655, 0.015, 0.8325]}
