# PR2 gripper box model in the gripper frame G (m): Gx approach, Gy between the fingertips, Gz right-handed.
# Design notes section 2; the target box is ours (recessed 7 mm from the fingertip front, 20 mm from the pads).
palm:         {min: [0.040, -0.0755, -0.026],  max: [0.138, 0.0755, 0.026]}
left_finger:  {min: [0.138,  0.0425, -0.0115], max: [0.185, 0.0755, 0.0115]}
right_finger: {min: [0.138, -0.0755, -0.0115], max: [0.185, -0.0425, 0.0115]}
space:        {min: [0.138, -0.0405, -0.0115], max: [0.185, 0.0405, 0.0115]}
target:       {min: [0.145, -0.020, -0.008],   max: [0.175, 0.020, 0.008]}
max_opening: 0.09
# The links as the gripper camera sees them (GripperModel::sightBox): what hides the points behind them in the hand
# filter (grasp_adjust.yaml, self_frame). The collision boxes above are larger than the real links; these are
# pr2_sim_bullet's URDF (urdf/pr2_gripper.urdf) with the fingers fully open: the palm box, and each fingertip link's
# two boxes as one.
sight:
  palm:         {min: [0.040, -0.045, -0.026],   max: [0.138, 0.045, 0.026]}
  left_finger:  {min: [0.130,  0.045, -0.0115],  max: [0.186, 0.060, 0.0115]}
  right_finger: {min: [0.130, -0.060, -0.0115],  max: [0.186, -0.045, 0.0115]}
