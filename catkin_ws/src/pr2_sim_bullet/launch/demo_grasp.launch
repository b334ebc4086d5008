<launch>
  <!-- The simulator and a scripted top grasp of the soup can with its actions; ends when the demo ends. -->
  <arg name="scene" default="$(find pr2_sim_bullet)/scenes/soup_can.yaml"/>
  <arg name="object" default="soup_can"/>
  <include file="$(find pr2_sim_bullet)/launch/sim.launch">
    <arg name="scene" value="$(arg scene)"/>
  </include>
  <node pkg="pr2_sim_bullet" type="grasp_demo" name="grasp_demo" output="screen" required="true">
    <param name="object" value="$(arg object)"/>
  </node>
</launch>
