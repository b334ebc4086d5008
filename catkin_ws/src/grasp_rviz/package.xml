<?xml version="1.0"?>
<package format="3">
  <name>grasp_rviz</name>
  <version>0.1.0</version>
  <description>
    rviz tooling for the near-field grasping stack: an interactive-marker grasp tester (score, adjust, search and
    execute a dragged gripper pose), a fingertip pressure display and a grasp panel (pluginlib rviz plugins), and
    ready rviz configurations for the simulator and a robot.
  </description>
  <maintainer email="dev@example.com">Near-field grasping team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>grasp_adjust</depend>
  <depend>interactive_markers</depend>
  <depend>pick_executive</depend>
  <depend>pluginlib</depend>
  <depend>reactive_tactile</depend>
  <depend>roscpp</depend>
  <depend>rviz</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>qtbase5-dev</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-pil</test_depend>
  <test_depend>xvfb</test_depend>

  <export>
    <rviz plugin="${prefix}/plugin_description.xml"/>
  </export>
</package>
