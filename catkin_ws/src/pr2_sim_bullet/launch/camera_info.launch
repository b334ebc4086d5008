<launch>
  <!-- Calibration of the simulated gripper stereo pair, in a named nodelet manager. -->
  <arg name="manager" default="sim_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="rate" default="30.0"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="camera_info" args="load pr2_sim_bullet/camera_info_publisher $(arg manager)">
    <param name="rate" value="$(arg rate)"/>
  </node>
</launch>
