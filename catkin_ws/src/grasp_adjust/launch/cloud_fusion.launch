<launch>
  <!-- Fuses clouds in an OctoMap (grasp_adjust/cloud_fusion). Join another manager with manager:=<name>
       start_manager:=false; plan on the fused map with grasp_adjust.launch cloud:=cloud_fusion/occupied_cloud. -->
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="map_frame" default="base_footprint"/>
  <arg name="clouds" default="[gripper_stereo/points2_cropped]"/>
  <arg name="max_ranges" default="[0.6]"/>
  <arg name="resolution" default="0.005"/>
  <arg name="self_frame" default="" doc="frame G of the hand carrying a camera: its own points are dropped (empty: off)"/>
  <arg name="gripper_model" default="$(find grasp_adjust)/config/gripper_model.yaml"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="cloud_fusion" args="load grasp_adjust/cloud_fusion $(arg manager)"
        output="screen">
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="self_frame" value="$(arg self_frame)"/>
    <param name="gripper_model" value="$(arg gripper_model)"/>
    <rosparam param="clouds" subst_value="true">$(arg clouds)</rosparam>
    <rosparam param="max_ranges" subst_value="true">$(arg max_ranges)</rosparam>
  </node>
</launch>
