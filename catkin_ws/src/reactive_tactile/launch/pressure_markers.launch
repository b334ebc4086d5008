<launch>
  <!-- Fingertip pressure display markers, in a named nodelet manager. -->
  <arg name="manager" default="tactile_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="pressure" default="pressure/l_gripper_motor" doc="PressureState topic"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="pressure_markers" args="load reactive_tactile/pressure_markers $(arg manager)">
    <remap from="pressure" to="$(arg pressure)"/>
  </node>
</launch>
