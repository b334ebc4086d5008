<launch>
  <!-- rviz with one of this package's configurations, and the grasp tester it drives. Included by the pipeline
       launch files with rviz:=true. -->
  <arg name="config" default="sim" doc="sim or robot: the file rviz/CONFIG.rviz of this package"/>
  <arg name="tester" default="true" doc="start the grasp tester"/>
  <arg name="frame" default="base_footprint"/>
  <arg name="cloud" default="gripper_stereo/points2"/>
  <arg name="table_height" default="0.75"/>
  <include if="$(arg tester)" file="$(find grasp_rviz)/launch/grasp_tester.launch">
    <arg name="frame" value="$(arg frame)"/>
    <arg name="cloud" value="$(arg cloud)"/>
    <arg name="table_height" value="$(arg table_height)"/>
  </include>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(find grasp_rviz)/rviz/$(arg config).rviz" output="screen"/>
</launch>
