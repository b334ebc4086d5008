cmake_minimum_required(VERSION 3.16)
project(reactive_tactile)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib actionlib_msgs geometry_msgs message_generation nodelet pluginlib
  roscpp sensor_msgs std_msgs tf2 tf2_eigen tf2_geometry_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)

add_message_files(FILES PressureState.msg)
add_service_files(FILES CompliantClose.srv AdjustGraspContacts.srv)
add_action_files(FILES ReactiveGrasp.action MoveGripper.action GripperCommand.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES reactive_tactile_core
  CATKIN_DEPENDS actionlib actionlib_msgs geometry_msgs message_runtime nodelet roscpp sensor_msgs std_msgs tf2_ros
    visualization_msgs
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core.
add_library(reactive_tactile_core src/fingertip_layout.cpp src/contact_detector.cpp src/reactive_grasp.cpp)

# ROS layer.
add_library(reactive_tactile_nodelets src/nodelets/pressure_markers.cpp src/nodelets/pressure_markers_nodelet.cpp
  src/nodelets/action_motion.cpp src/nodelets/ros_touch_source.cpp src/nodelets/reactive_grasp_server.cpp
  src/nodelets/reactive_grasp_nodelet.cpp)
target_link_libraries(reactive_tactile_nodelets reactive_tactile_core ${catkin_LIBRARIES})
add_dependencies(reactive_tactile_nodelets ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS reactive_tactile_core reactive_tactile_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_fingertip_layout.cpp test/test_contact_detector.cpp
    test/test_reactive_grasp.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core reactive_tactile_core gtest_main)
  add_rostest_gtest(${PROJECT_NAME}_test_pressure_markers test/pressure_markers.test test/test_pressure_markers.cpp)
  target_link_libraries(${PROJECT_NAME}_test_pressure_markers ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_pressure_markers ${PROJECT_NAME}_generate_messages_cpp)
  # The ROS layer against fake motion servers and a scripted pressure stream (no simulator).
  add_rostest_gtest(${PROJECT_NAME}_test_bad_input test/reactive_grasp_bad_input.test test/test_bad_input.cpp)
  target_link_libraries(${PROJECT_NAME}_test_bad_input ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_bad_input ${PROJECT_NAME}_generate_messages_cpp)
endif()
