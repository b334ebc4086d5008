<launch>
  <!-- The pick executive (actions `pickup` and `clear_table`) as a nodelet. Join the simulator's manager with manager:=sim_manager
       start_manager:=false; cloud: the organised gripper stereo cloud (see README for why not points2_cropped). -->
  <arg name="manager" default="pick_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="cloud" default="gripper_stereo/points2"/>
  <arg name="image" default="gripper_stereo/left/image_raw"
       doc="the gripper camera's raw left image, the frames its clouds are made of (timing only: frame-to-grasp latency)"/>
  <arg name="image_rect" default="gripper_stereo/textured/left/image_rect"
       doc="the rectified left image the chain matches, and its disparity (timing only: the latency's stages)"/>
  <arg name="disparity" default="gripper_stereo/textured/disparity"/>
  <arg name="head_cloud" default="head_stereo/points2" doc="the head's cloud, for AUTO pregrasps (read once per pickup)"/>
  <arg name="table_height" default="0.75"/>
  <arg name="hand_model" default="$(find grasp_adjust)/config/gripper_model.yaml"
       doc="grasp_adjust's box model: the hand's own points are removed from multi-view clouds with it"/>
  <arg name="config" default="$(find pick_executive)/config/pick_executive.yaml"/>
  <!-- the hand's interfaces, the stack's actions and the pose frame (defaults: the simulator's names) -->
  <arg name="move_action" default="move_gripper"/>
  <arg name="gripper_action" default="gripper_command"/>
  <arg name="pressure" default="pressure"/>
  <arg name="joint_states" default="joint_states"/>
  <arg name="frame" default="base_footprint" doc="gravity-aligned frame (z up) of the pregrasps"/>
  <arg name="workspace_centre" default="[0.6, 0.0]" doc="x, y the fixed pregrasps look at"/>
  <arg name="bin_position" default="[0.6, -0.65, 0.63]" doc="clear_table releases objects here"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="pick_executive" args="load pick_executive/pick_executive $(arg manager)"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="table_height" value="$(arg table_height)"/>
    <param name="frame" value="$(arg frame)"/>
    <param name="hand_model" value="$(arg hand_model)"/>
    <rosparam param="workspace_centre" subst_value="true">$(arg workspace_centre)</rosparam>
    <rosparam param="bin_position" subst_value="true">$(arg bin_position)</rosparam>
    <remap from="cloud" to="$(arg cloud)"/>
    <remap from="image" to="$(arg image)"/>
    <remap from="image_rect" to="$(arg image_rect)"/>
    <remap from="disparity" to="$(arg disparity)"/>
    <remap from="head_cloud" to="$(arg head_cloud)"/>
    <remap from="move_gripper" to="$(arg move_action)"/>
    <remap from="gripper_command" to="$(arg gripper_action)"/>
    <remap from="pressure" to="$(arg pressure)"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
  </node>
</launch>
