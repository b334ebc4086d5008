<launch>
  <!-- The reactive grasp server (action reactive_grasp, services compliant_close and adjust_grasp_contacts) in a
       named nodelet manager. Against pr2_sim_bullet: start_manager:=false manager:=sim_manager joins the
       simulator's manager (the defaults of the action, topic and frame names are the simulator's). -->
  <arg name="manager" default="tactile_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="pressure" default="pressure" doc="PressureState topic"/>
  <arg name="config" default="$(find reactive_tactile)/config/reactive_grasp.yaml"/>
  <arg name="sample_timeout" default="0.5"
       doc="s of ROS time without a pressure sample before STALE_PRESSURE_DATA; a simulator run faster than real time
            needs more (its delivery delays are wall time, multiplied by the factor)"/>
  <!-- names of the hand's interfaces (the simulator's by default; a robot's adapters otherwise) -->
  <arg name="move_action" default="move_gripper"/>
  <arg name="gripper_action" default="gripper_command"/>
  <arg name="joint_states" default="joint_states"/>
  <arg name="world_frame" default="world"/>
  <arg name="gripper_frame" default="r_gripper_palm_link"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="reactive_grasp_server"
        args="load reactive_tactile/reactive_grasp $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="sample_timeout" value="$(arg sample_timeout)"/>
    <param name="move_action" value="$(arg move_action)"/>
    <param name="gripper_action" value="$(arg gripper_action)"/>
    <param name="joint_states" value="$(arg joint_states)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="gripper_frame" value="$(arg gripper_frame)"/>
    <remap from="pressure" to="$(arg pressure)"/>
  </node>
</launch>
