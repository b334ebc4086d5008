<launch>
  <!-- The reactive grasp server (action reactive_grasp, services compliant_close and adjust_grasp_contacts) in a
       named nodelet manager. Against pr2_sim_bullet: start_manager:=false manager:=sim_manager joins the
       simulator's manager (the defaults of the action, topic and frame names are the simulator's). -->
  <arg name="manager" default="tactile_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="pressure" default="pressure" doc="PressureState topic"/>
  <arg name="config" default="$(find reactive_tactile)/config/reactive_grasp.yaml"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="reactive_grasp_server"
        args="load reactive_tactile/reactive_grasp $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="pressure" to="$(arg pressure)"/>
  </node>
</launch>
