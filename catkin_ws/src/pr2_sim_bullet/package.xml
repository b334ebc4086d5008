<?xml version="1.0"?>
<package format="3">
  <name>pr2_sim_bullet</name>
  <version>0.1.0</version>
  <description>
    Bullet simulator of the PR2 gripper with synthetic WGE100 stereo frames, projector texture and fingertip
    pressure.
  </description>
  <maintainer email="dev@example.com">Near-field grasping team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>gripper_stereo_driver</depend>
  <depend>rosgraph_msgs</depend>
  <depend>roslib</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>

  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>reactive_tactile</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>
  <depend>assimp</depend>
  <depend>libopencv-dev</depend>
  <depend>libosmesa6-dev</depend>

  <test_depend>rostest</test_depend>
  <test_depend>stereo_image_proc</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roslaunch</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
