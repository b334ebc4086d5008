<library path="lib/libpr2_sim_bullet_nodelets">
  <class name="pr2_sim_bullet/simulator" type="pr2_sim_bullet::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Bullet simulator of the PR2 gripper: clock, tf, stereo frames with projector, pressure, actions.</description>
  </class>
</library>
