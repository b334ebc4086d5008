cmake_minimum_required(VERSION 3.16)
project(grasp_rviz)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs grasp_adjust interactive_markers pick_executive
  pluginlib reactive_tactile roscpp rviz sensor_msgs std_srvs tf2_eigen tf2_geometry_msgs tf2_ros tf2_sensor_msgs
  visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES grasp_rviz_core
  CATKIN_DEPENDS actionlib geometry_msgs grasp_adjust interactive_markers pick_executive pluginlib
    reactive_tactile roscpp rviz sensor_msgs std_srvs tf2_eigen tf2_geometry_msgs tf2_ros tf2_sensor_msgs visualization_msgs
  DEPENDS EIGEN3)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: colour maps shared by the displays and the tester.
add_library(grasp_rviz_core src/colour_map.cpp)

# The interactive-marker grasp tester (a node: it talks only to rviz and to action servers).
add_executable(grasp_tester src/nodelets/grasp_tester.cpp src/nodelets/grasp_tester_node.cpp)
target_link_libraries(grasp_tester grasp_rviz_core ${catkin_LIBRARIES})
add_dependencies(grasp_tester ${catkin_EXPORTED_TARGETS})

# rviz plugins (pluginlib): the fingertip pressure display and the grasp panel. Qt's moc runs on their headers.
set(CMAKE_AUTOMOC ON)
add_library(grasp_rviz_plugins src/rviz/fingertip_pressure_display.cpp src/rviz/fingertip_pressure_display.h
  src/rviz/grasp_panel.cpp src/rviz/grasp_panel.h)
# rviz and Ogre headers are not -Wextra clean.
target_compile_options(grasp_rviz_plugins PRIVATE -Wno-unused-parameter -Wno-deprecated-copy -Wno-register)
target_link_libraries(grasp_rviz_plugins grasp_rviz_core ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(grasp_rviz_plugins ${catkin_EXPORTED_TARGETS})
set(CMAKE_AUTOMOC OFF)

install(TARGETS grasp_rviz_core grasp_rviz_plugins grasp_tester
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_colour_map.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core grasp_rviz_core gtest_main)
  # The tester driven through its interactive-marker feedback topic against a real grasp_adjust server.
  add_rostest_gtest(${PROJECT_NAME}_test_grasp_tester test/grasp_tester.test test/test_grasp_tester.cpp)
  target_link_libraries(${PROJECT_NAME}_test_grasp_tester ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_grasp_tester grasp_tester ${catkin_EXPORTED_TARGETS})
  # rviz under Xvfb with sim.rviz against the simulator: plugins load, displays render, a screenshot.
  add_rostest(test/rviz_sim.test DEPENDENCIES grasp_rviz_plugins grasp_tester)
endif()
