<?xml version="1.0"?>
<package format="3">
  <name>pick_executive</name>
  <version>0.1.0</version>
  <description>
    Pick executive of the near-field grasping stack: the Pickup action sequencing pregrasp, gripper stereo cloud,
    grasp_adjust's global and local search, reactive_tactile's grasp, lift and hold verdict; the whole stack in one
    nodelet manager on pr2_sim_bullet.
  </description>
  <maintainer email="dev@example.com">Near-field grasping team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>grasp_adjust</depend>
  <depend>nodelet</depend>
  <depend>pcl_conversions</depend>
  <depend>libpcl-all-dev</depend>
  <depend>pluginlib</depend>
  <depend>reactive_tactile</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>stereo_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_sensor_msgs</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <!-- launch/sim_pipeline.launch starts the stereo chain and the simulator -->
  <exec_depend>gripper_stereo_driver</exec_depend>
  <!-- the experiment runner (scripts/run_experiments) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>pr2_sim_bullet</exec_depend>

  <test_depend>pr2_sim_bullet</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-nose</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
