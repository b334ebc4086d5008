<launch>
  <!-- Grasp adjustment server as a nodelet. Join another chain's manager with manager:=<name> start_manager:=false. -->
  <arg name="manager" default="grasp_manager" doc="nodelet manager to load into"/>
  <arg name="start_manager" default="true" doc="start the manager here"/>
  <arg name="cloud" default="gripper_stereo/points2" doc="input point cloud topic"/>
  <arg name="working_frame" default="base_footprint" doc="gravity-aligned frame (z up) of the table height"/>
  <arg name="gripper_model" default="$(find grasp_adjust)/config/gripper_model.yaml"/>
  <arg name="self_frame" default="" doc="frame G of the hand carrying the camera: its own points are removed (empty: off)"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="adjust_grasp" args="load grasp_adjust/adjust_grasp $(arg manager)" output="screen">
    <remap from="cloud_in" to="$(arg cloud)"/>
    <param name="working_frame" value="$(arg working_frame)"/>
    <param name="gripper_model" value="$(arg gripper_model)"/>
    <rosparam file="$(find grasp_adjust)/config/grasp_adjust.yaml" command="load"/>
    <param name="self_frame" value="$(arg self_frame)"/>
  </node>
</launch>
