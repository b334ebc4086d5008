<?xml version="1.0"?>
<robot name="ghost">
  <link name="ghost">
    <inertial><mass value="0.1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
</robot>
