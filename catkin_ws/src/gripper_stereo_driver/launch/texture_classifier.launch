<launch>
  <!-- Projector state from texture energy, for cameras whose projector has no state stream. -->
  <arg name="manager" default="gripper_stereo_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="image" default="gripper_stereo/left/image_raw"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="texture_classifier" args="load gripper_stereo_driver/texture_classifier $(arg manager)">
    <remap from="image" to="$(arg image)"/>
  </node>
</launch>
