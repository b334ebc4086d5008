<launch>
  <!-- The Bullet simulator in a named nodelet manager (the stereo driver can join it for zero-copy frames).
       Everything runs headless (OSMesa rendering, no window); `headless` is kept for launch files that pass it. -->
  <arg name="scene" default="$(find pr2_sim_bullet)/scenes/soup_can.yaml"/>
  <arg name="manager" default="sim_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="camera_rate" default="10.0"/>         <!-- Hz of simulated time, gripper and head pairs -->
  <arg name="pressure_rate" default="25.0"/>       <!-- Hz -->
  <arg name="real_time_factor" default="1.0"/>     <!-- simulated seconds per wall second at most -->
  <arg name="encoding" default="bayer_bggr8"/>     <!-- or mono8 -->
  <arg name="projector_mode" default="2"/>         <!-- 0 off, 1 on, 2 alternate -->
  <arg name="canvas_scale" default="0.9"/>         <!-- renderer's canvas pixels per image pixel at the centre -->
  <arg name="headless" default="true"/>
  <arg name="home_clearance" default="0.18"
       doc="m, fingertips above the table at the hand's start (the paper's top pregrasp); higher for tall objects"/>
  <arg name="friction_anchors" default="true"
       doc="Bullet friction anchors on the fingertip pads (held objects do not creep down them); false to compare"/>
  <arg name="friction_directions" default="2"
       doc="friction rows per contact point: 2, or 1 (Bullet's default, held cylinders roll out) to compare"/>
  <param name="/use_sim_time" value="true"/>
  <!-- 8 worker threads: the whole stack can share this manager, and the actions' clients block threads while they
       wait; with the default 4 the simulator's own services could starve. -->
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="8"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="simulator" args="load pr2_sim_bullet/simulator $(arg manager)"
        output="screen">
    <param name="scene" value="$(arg scene)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
    <param name="pressure_rate" value="$(arg pressure_rate)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="encoding" value="$(arg encoding)"/>
    <param name="projector_mode" value="$(arg projector_mode)"/>
    <param name="canvas_scale" value="$(arg canvas_scale)"/>
    <param name="home_clearance" value="$(arg home_clearance)"/>
    <param name="friction_anchors" value="$(arg friction_anchors)"/>
    <param name="friction_directions" value="$(arg friction_directions)"/>
  </node>
</launch>
