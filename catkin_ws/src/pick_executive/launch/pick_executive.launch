<launch>
  <!-- The pick executive (action `pickup`) as a nodelet. Join the simulator's manager with manager:=sim_manager
       start_manager:=false; cloud: the organised gripper stereo cloud (see README for why not points2_cropped). -->
  <arg name="manager" default="pick_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="cloud" default="gripper_stereo/points2"/>
  <arg name="table_height" default="0.75"/>
  <arg name="config" default="$(find pick_executive)/config/pick_executive.yaml"/>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="pick_executive" args="load pick_executive/pick_executive $(arg manager)"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="table_height" value="$(arg table_height)"/>
    <remap from="cloud" to="$(arg cloud)"/>
  </node>
</launch>
