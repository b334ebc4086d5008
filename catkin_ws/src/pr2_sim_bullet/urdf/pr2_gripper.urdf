<?xml version="1.0"?>
<!--
  PR2 parallel-jaw gripper for the simulator, written plainly (no xacro, no pr2_description on this platform).

  Frame of r_gripper_palm_link = the planner's frame G (design notes section 2): origin at the wrist roll link, x
  forward (approach), y along the axis between the fingertips, z by the right-hand rule. The palm is the planner's
  palm box narrowed to the real palm's width; the finger links are the fingertips where the 22-cell pads sit, in the
  frames of reactive_tactile's FingertipLayout: x along the finger to the tip (tip face at x = 0.032), the left pad
  face at y = -0.015 facing the other finger, the right fingertip mirrored in y. Each finger joint value is the
  distance of its pad from the palm's centre plane, so the gap between the pads is the sum of the two (0-0.09 m).
  The fingers are coupled on the robot; the mimic tag records that, and the simulator drives both to half the
  commanded gap.
-->
<robot name="pr2_gripper">
  <link name="r_gripper_palm_link">
    <inertial>
      <origin xyz="0.09 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0011"/>
    </inertial>
    <visual>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.098 0.090 0.052"/></geometry>
      <material name="palm_grey"><color rgba="0.35 0.35 0.38 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.098 0.090 0.052"/></geometry>
    </collision>
  </link>

  <link name="r_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0.008 -0.0075 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="0.016 -0.0075 0"/>
      <geometry><box size="0.032 0.015 0.023"/></geometry>
      <material name="tip_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.016 -0.0075 0"/>
      <geometry><box size="0.032 0.015 0.023"/></geometry>
    </collision>
    <!-- The proximal finger link, carried along with the tip. -->
    <collision>
      <origin xyz="-0.012 -0.004 0"/>
      <geometry><box size="0.024 0.008 0.018"/></geometry>
    </collision>
  </link>

  <link name="r_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0.008 0.0075 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="0.016 0.0075 0"/>
      <geometry><box size="0.032 0.015 0.023"/></geometry>
      <material name="tip_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.016 0.0075 0"/>
      <geometry><box size="0.032 0.015 0.023"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.012 0.004 0"/>
      <geometry><box size="0.024 0.008 0.018"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_tip_link"/>
    <origin xyz="0.154 0.015 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" effort="100" velocity="0.04"/>
  </joint>

  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_finger_tip_link"/>
    <origin xyz="0.154 -0.015 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" effort="100" velocity="0.04"/>
    <mimic joint="r_gripper_l_finger_joint"/>
  </joint>

  <!--
    Sensor frames (links without geometry on fixed joints). The near-field stereo camera sits on top of the palm as
    in the paper's figure 3, 10 cm above the palm's centre plane, 30 mm baseline along G y, looking forward and 34 deg
    down over the palm's front edge so that the space between the fingertips (about 16 cm away, beyond the 10 cm
    minimum range) is in the middle of the view; the dot projector sits between and above the two cameras. Optical frames: z forward, x image right (-G y), y image down.
  -->
  <link name="r_gripper_stereo_left_optical_frame"/>
  <link name="r_gripper_stereo_right_optical_frame"/>
  <link name="r_gripper_projector_optical_frame"/>
  <joint name="r_gripper_stereo_left_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_stereo_left_optical_frame"/>
    <origin xyz="0.05 0.015 0.10" rpy="-2.1642 0 -1.5708"/>
  </joint>
  <joint name="r_gripper_stereo_right_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_stereo_right_optical_frame"/>
    <origin xyz="0.05 -0.015 0.10" rpy="-2.1642 0 -1.5708"/>
  </joint>
  <joint name="r_gripper_projector_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_projector_optical_frame"/>
    <origin xyz="0.05 0.0 0.115" rpy="-2.1642 0 -1.5708"/>
  </joint>
</robot>
