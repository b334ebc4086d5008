# Fingertip pressure, the same fields as the PR2's pr2_msgs/PressureState.
# Each array has 22 raw capacitive readings (counts; about 600/N back and tip, 400/N sides, 1600/N pad).
# Cell order: 0 back, 1 and 6 the sides, 2-5 the tip (2 and 5 the corners), 7-21 the 5 x 3 pad in rows from
# tip to palm (7-9, 10-12, 13-15, 16-18, 19-21). Readings drift: subtract a per-cell baseline before use.
Header header          # stamp: sampling time; frame_id unused (cells are placed in the fingertip link frames)
int16[] l_finger_tip   # left fingertip (frame l_gripper_l_finger_tip_link)
int16[] r_finger_tip   # right fingertip (frame l_gripper_r_finger_tip_link), y and z mirrored
