<?xml version="1.0"?>
<!-- A mug as a URDF object: a cylinder body and a box handle (one link; the simulator reads its first link). -->
<robot name="mug">
  <link name="mug">
    <inertial>
      <mass value="0.25"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.04" length="0.095"/></geometry>
      <material name="mug_blue"><color rgba="0.2 0.35 0.8 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.052 0 0"/>
      <geometry><box size="0.024 0.012 0.06"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.04" length="0.095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.052 0 0"/>
      <geometry><box size="0.024 0.012 0.06"/></geometry>
    </collision>
  </link>
</robot>
