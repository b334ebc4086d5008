<?xml version="1.0"?>
<!-- The paper's figure 2 in boxes: a detergent bottle whose body (5 x 8 x 12 cm) has a lower part protruding 4 cm
     behind it (4 x 7 x 9 cm), the way a jug's handle side does. From the robot's head, above and in front, the body
     hides the protrusion completely (its top is 3 cm below the body's and in the body's shadow). The link frame is
     at the body's centre (6 cm above its bottom); x points away from the robot (the protrusion's side). One link: the simulator
     reads its first link. -->
<robot name="detergent_bottle">
  <link name="detergent_bottle">
    <inertial>
      <origin xyz="0.012 0 -0.005"/>
      <mass value="0.6"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.05 0.08 0.12"/></geometry>
      <material name="detergent_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.045 0 -0.015"/>
      <geometry><box size="0.04 0.07 0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.05 0.08 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.045 0 -0.015"/>
      <geometry><box size="0.04 0.07 0.09"/></geometry>
    </collision>
  </link>
</robot>
