<launch>
  <!-- The gripper stereo chain in one nodelet manager: (camera source) -> projector sync -> rectify -> disparity ->
       point cloud. Topics live under $(arg camera): raw pairs in left/ and right/, the projector-lit stream in
       textured/, the dark one in plain/, and the clouds points2 (organised) and points2_cropped (the planner's box,
       voxel-filtered). The simulator, this chain and grasp_adjust can share one manager (manager:=sim_manager
       start_manager:=false). -->
  <arg name="manager" default="gripper_stereo_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="camera" default="gripper_stereo"/>
  <!-- sim: the simulator publishes the raw pairs and the projector state; driver: the robot's own camera driver
       does (the PR2's wge100_camera on its forearm/gripper pair); v4l2: two UVC webcams; replay: files -->
  <arg name="source" default="sim"/>
  <!-- 0 off, 1 on, 2 alternate (textured and plain frames interleaved) -->
  <arg name="projector_mode" default="2"/>
  <!-- how the projector is commanded: service (simulator or robot driver), serial (projector board), none -->
  <arg name="projector_backend" default="$(eval 'service' if arg('source') in ('sim', 'driver') else 'none')"/>
  <arg name="projector_service" default="/set_projector_mode"/>
  <arg name="serial_device" default="/dev/ttyACM0"/>
  <!-- which frames the stereo chain uses: textured (projector lit), plain, or raw (every frame, no projector sync) -->
  <arg name="stream" default="$(eval 'textured' if arg('source') in ('sim', 'driver') else 'raw')"/>
  <arg name="crop_frame" default="r_gripper_palm_link"/>
  <arg name="use_color" default="true"/>
  <!-- camera source (v4l2 / replay) -->
  <arg name="left_device" default="/dev/video0"/>
  <arg name="right_device" default="/dev/video1"/>
  <arg name="left_source" default=""/>
  <arg name="right_source" default=""/>
  <arg name="replay_rate" default="10.0"/>
  <arg name="left_camera_info_url" default=""/>
  <arg name="right_camera_info_url" default=""/>
  <arg name="frame_id" default="r_gripper_stereo_left_optical_frame"/>

  <!-- the chain's nodelets live in $(arg camera): name the manager absolutely. Their node names differ from their
       topics: a nodelet named like a topic it remaps (e.g. disparity) gets the remap applied to its own name. -->
  <arg name="manager_path" value="$(eval arg('manager') if arg('manager').startswith('/') else '/' + arg('manager'))"/>
  <arg name="prefix" value="$(eval '' if arg('stream') == 'raw' else arg('stream') + '/')"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <group ns="$(arg camera)">
    <node if="$(eval arg('source') not in ('sim', 'driver'))" pkg="nodelet" type="nodelet" name="camera_source"
          args="load gripper_stereo_driver/camera_source $(arg manager_path)" output="screen">
      <param name="input" value="$(arg source)"/>
      <param name="left_device" value="$(arg left_device)"/>
      <param name="right_device" value="$(arg right_device)"/>
      <param name="left_source" value="$(arg left_source)"/>
      <param name="right_source" value="$(arg right_source)"/>
      <param name="rate" value="$(arg replay_rate)"/>
      <param name="left_camera_info_url" value="$(arg left_camera_info_url)"/>
      <param name="right_camera_info_url" value="$(arg right_camera_info_url)"/>
      <param name="frame_id" value="$(arg frame_id)"/>
    </node>
    <node if="$(eval arg('stream') != 'raw')" pkg="nodelet" type="nodelet" name="projector_sync"
          args="load gripper_stereo_driver/projector_sync $(arg manager_path)" output="screen">
      <param name="mode" value="$(arg projector_mode)"/>
      <param name="backend" value="$(arg projector_backend)"/>
      <param name="projector_service" value="$(arg projector_service)"/>
      <param name="serial_device" value="$(arg serial_device)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="stereo_rectify" args="load gripper_stereo_driver/rectify $(arg manager_path)"
          output="screen">
      <remap from="left/image_raw" to="$(arg prefix)left/image_raw"/>
      <remap from="left/camera_info" to="$(arg prefix)left/camera_info"/>
      <remap from="right/image_raw" to="$(arg prefix)right/image_raw"/>
      <remap from="right/camera_info" to="$(arg prefix)right/camera_info"/>
      <remap from="left/image_rect" to="$(arg prefix)left/image_rect"/>
      <remap from="right/image_rect" to="$(arg prefix)right/image_rect"/>
      <remap from="left/image_rect_color" to="$(arg prefix)left/image_rect_color"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="stereo_disparity" args="load gripper_stereo_driver/disparity $(arg manager_path)"
          output="screen">
      <rosparam command="load" file="$(find gripper_stereo_driver)/config/near_field.yaml"/>
      <remap from="left/image_rect" to="$(arg prefix)left/image_rect"/>
      <remap from="left/camera_info" to="$(arg prefix)left/camera_info"/>
      <remap from="right/image_rect" to="$(arg prefix)right/image_rect"/>
      <remap from="right/camera_info" to="$(arg prefix)right/camera_info"/>
      <remap from="disparity" to="$(arg prefix)disparity"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="stereo_cloud" args="load gripper_stereo_driver/point_cloud $(arg manager_path)"
          output="screen">
      <param name="crop_frame" value="$(arg crop_frame)"/>
      <param name="use_color" value="$(arg use_color)"/>
      <remap from="left/image_rect_color" to="$(arg prefix)left/image_rect_color"/>
      <remap from="left/image_rect" to="$(arg prefix)left/image_rect"/>
      <remap from="left/camera_info" to="$(arg prefix)left/camera_info"/>
      <remap from="right/camera_info" to="$(arg prefix)right/camera_info"/>
      <remap from="disparity" to="$(arg prefix)disparity"/>
    </node>
  </group>
</launch>
