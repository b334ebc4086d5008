<?xml version="1.0"?>
<package format="3">
  <name>grasp_adjust</name>
  <version>0.1.0</version>
  <description>
    Grasp adjustment and re-planning from a near-field point cloud: the seven-feature cost function of the paper
    with global and local search, as a ROS-free library and an actionlib nodelet.
  </description>
  <maintainer email="dev@example.com">Near-field grasping team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>nodelet</depend>
  <depend>pcl_conversions</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>libpcl-all-dev</depend>
  <depend>octomap</depend>
  <depend>std_srvs</depend>
  <depend>yaml-cpp</depend>

  <test_depend>rostest</test_depend>
  <test_depend>pr2_sim_bullet</test_depend>
  <test_depend>gripper_stereo_driver</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roslaunch</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
