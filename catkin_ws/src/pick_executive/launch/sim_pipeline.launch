<launch>
  <!-- The whole stack in ONE nodelet manager (sim_manager): the Bullet simulator, the gripper stereo chain,
       grasp_adjust, the reactive grasp and the pick executive, so images, clouds and pressure pass as shared
       pointers without copies. Send a pick_executive/Pickup goal to /pickup. -->
  <arg name="head_cloud" default="true"
       doc="run the stereo chain on the head pair too (head_stereo/points2; it computes only while subscribed: AUTO pregrasps, rviz)"/>
  <arg name="rviz" default="false" doc="also start rviz with grasp_rviz's sim.rviz and the grasp tester"/>
  <arg name="scene" default="$(find pr2_sim_bullet)/scenes/soup_can.yaml"/>
  <arg name="table_height" default="0.75" doc="m, the scene's table top (all of pr2_sim_bullet's scenes: 0.75)"/>
  <arg name="camera_rate" default="10.0" doc="Hz of simulated time"/>
  <arg name="real_time_factor" default="1.0"/>
  <!-- s of simulated time the reactive grasp waits for a pressure sample: delivery delays in the shared manager are
       wall time, so above real time they stretch by the factor (0.5 s is the robot's value) -->
  <arg name="sample_timeout" default="$(eval max(0.5, 0.25 * float(arg('real_time_factor'))))"/>
  <arg name="projector_mode" default="2" doc="0 off, 1 on, 2 alternate"/>
  <arg name="stream" default="textured"
       doc="frames the stereo chain matches: textured (projector lit), plain (unlit) or raw (all; with projector_mode 0)"/>
  <!-- organised cloud: grasp_adjust's integral-image normals need it; it crops and voxel-filters itself -->
  <arg name="cloud" default="gripper_stereo/points2"/>
  <arg name="fused_map" default="false"
       doc="also fuse the gripper and head clouds in grasp_adjust's cloud_fusion (OctoMap) and let grasp_adjust's own input (the tester's goals) be the map; the executive's pickups send their clouds in the goal (multi-view: Pickup views)"/>

  <arg name="friction_anchors" default="true"
       doc="the simulator's friction anchors on the fingertip pads (pr2_sim_bullet README, Physics); false to compare"/>
  <arg name="friction_directions" default="2"
       doc="the simulator's friction rows per contact point (pr2_sim_bullet README, Physics); 1 to compare"/>

  <include file="$(find pr2_sim_bullet)/launch/sim.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="friction_anchors" value="$(arg friction_anchors)"/>
    <arg name="friction_directions" value="$(arg friction_directions)"/>
    <arg name="manager" value="sim_manager"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="projector_mode" value="$(arg projector_mode)"/>
    <!-- the hand starts high (tall objects), the executive moves it to the pregrasp -->
    <arg name="home_clearance" value="0.4"/>
  </include>
  <include file="$(find gripper_stereo_driver)/launch/gripper_stereo.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="projector_mode" value="$(arg projector_mode)"/>
    <arg name="stream" value="$(arg stream)"/>
  </include>
  <!-- The head's stereo pair through the same chain (no projector; near_field.yaml's 16-111 px disparities are
       0.63-4.3 m at the head's f = 772 px and 9 cm baseline, which holds the table): head_stereo/points2. -->
  <include if="$(arg head_cloud)" file="$(find gripper_stereo_driver)/launch/gripper_stereo.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="camera" value="head_stereo"/>
    <arg name="stream" value="raw"/>
    <arg name="projector_backend" value="none"/>
    <arg name="crop_frame" value="base_footprint"/>
  </include>
  <include if="$(arg fused_map)" file="$(find grasp_adjust)/launch/cloud_fusion.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="clouds" value="[$(arg cloud), head_stereo/points2]"/>
    <arg name="max_ranges" value="[0.6, 1.5]"/>
    <arg name="self_frame" value="r_gripper_palm_link"/>
  </include>
  <include file="$(find grasp_adjust)/launch/grasp_adjust.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="cloud" value="$(eval 'cloud_fusion/occupied_cloud' if arg('fused_map') else arg('cloud'))"/>
    <arg name="working_frame" value="base_footprint"/>
    <arg name="self_frame" value="r_gripper_palm_link"/>
  </include>
  <include file="$(find reactive_tactile)/launch/reactive_grasp.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="pressure" value="pressure"/>
    <arg name="sample_timeout" value="$(arg sample_timeout)"/>
  </include>
  <include file="$(find pick_executive)/launch/pick_executive.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="start_manager" value="false"/>
    <arg name="cloud" value="$(arg cloud)"/>
    <arg name="image_rect" value="$(eval 'gripper_stereo/' + ('' if arg('stream') == 'raw' else arg('stream') + '/') + 'left/image_rect')"/>
    <arg name="disparity" value="$(eval 'gripper_stereo/' + ('' if arg('stream') == 'raw' else arg('stream') + '/') + 'disparity')"/>
    <arg name="table_height" value="$(arg table_height)"/>
  </include>
  <include if="$(arg rviz)" file="$(find grasp_rviz)/launch/rviz.launch">
    <arg name="config" value="sim"/>
    <arg name="frame" value="base_footprint"/>
    <arg name="cloud" value="$(arg cloud)"/>
    <arg name="table_height" value="$(arg table_height)"/>
  </include>
</launch>
