<launch>
  <!-- The interactive-marker grasp tester. In rviz: an InteractiveMarkers display on /grasp_tester/update, a
       MarkerArray display on /grasp_tester/results; right-click the gripper for the menu. -->
  <arg name="frame" default="base_footprint" doc="frame of the marker (empty: the first cloud's frame)"/>
  <arg name="cloud" default="gripper_stereo/points2" doc="cloud for 'Snap to cloud' (read once per snap)"/>
  <arg name="table_height" default="0.75" doc="m, the table top along the frame's z"/>
  <arg name="gripper_model" default="$(find grasp_adjust)/config/gripper_model.yaml" doc="as grasp_adjust's"/>
  <arg name="adjust_action" default="adjust_grasp"/>
  <arg name="pickup_action" default="pickup"/>
  <arg name="reset_service" default="reset" doc="std_srvs/Trigger that reloads the scene (the simulator's)"/>
  <node pkg="grasp_rviz" type="grasp_tester" name="grasp_tester" output="screen">
    <param name="frame" value="$(arg frame)"/>
    <param name="table_height" value="$(arg table_height)"/>
    <param name="gripper_model" value="$(arg gripper_model)"/>
    <remap from="cloud" to="$(arg cloud)"/>
    <remap from="adjust_grasp" to="$(arg adjust_action)"/>
    <remap from="pickup" to="$(arg pickup_action)"/>
    <remap from="reset" to="$(arg reset_service)"/>
  </node>
</launch>
