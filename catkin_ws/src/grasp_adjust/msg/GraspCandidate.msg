# One evaluated grasp pose.
geometry_msgs/PoseStamped pose   # pose of the gripper frame G (wrist roll link: Gx approach, Gy between fingertips)
float64 cost                     # weighted sum of the features; lower is better (good grasps are negative)
float64 gripper_opening          # m, suggested finger gap: object width seen in the space box plus a margin, 0..0.09
grasp_adjust/GraspFeatures features
