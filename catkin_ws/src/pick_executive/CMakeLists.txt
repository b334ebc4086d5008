cmake_minimum_required(VERSION 3.16)
project(pick_executive)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib actionlib_msgs geometry_msgs grasp_adjust message_generation nodelet
  pcl_conversions pluginlib reactive_tactile roscpp sensor_msgs stereo_msgs tf2_eigen tf2_ros tf2_sensor_msgs)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters search segmentation)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
catkin_python_setup()

add_action_files(FILES ClearTable.action Pickup.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pick_executive_core
  CATKIN_DEPENDS actionlib actionlib_msgs geometry_msgs grasp_adjust message_runtime nodelet pcl_conversions
    reactive_tactile roscpp sensor_msgs stereo_msgs tf2_eigen tf2_ros tf2_sensor_msgs
  DEPENDS EIGEN3 OpenCV PCL)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core: pregrasps, back-off, hold verdict, tabletop clusters for the AUTO pregrasp.
add_library(pick_executive_core src/pick_core.cpp src/tabletop.cpp)
# grasp_adjust: its ROS-free core only (the gripper box model the tabletop code poses).
target_link_libraries(pick_executive_core ${OpenCV_LIBRARIES} ${PCL_LIBRARIES} ${grasp_adjust_LIBRARIES})

# ROS layer.
add_library(pick_executive_nodelets src/nodelets/pick_executive.cpp src/nodelets/pick_executive_nodelet.cpp)
target_link_libraries(pick_executive_nodelets pick_executive_core ${catkin_LIBRARIES})
add_dependencies(pick_executive_nodelets ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

install(TARGETS pick_executive_core pick_executive_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The experiment runner (experiments of the paper, reports, the main demo).
catkin_install_python(PROGRAMS scripts/run_experiments DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  # The simulator only for the tests (it does not depend on this package: no cycle).
  find_package(pr2_sim_bullet REQUIRED)
  roslaunch_add_file_check(launch)
  # The runner's report maths, scene generation and figures (plain Python, no ROS master).
  catkin_add_nosetests(test/test_experiments.py)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_pick_core.cpp test/test_tabletop.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core pick_executive_core gtest_main)
  # The whole stack in the simulator: a TOP pickup of the soup can with global search and the reactive grasp.
  add_rostest_gtest(${PROJECT_NAME}_test_sim_pickup test/sim_pickup.test test/test_sim_pickup.cpp)
  target_include_directories(${PROJECT_NAME}_test_sim_pickup SYSTEM PRIVATE ${pr2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_sim_pickup pick_executive_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_sim_pickup ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS}
    ${pr2_sim_bullet_EXPORTED_TARGETS})
  # Several scenes on one stack: SIDE pickup, NOTHING_SEEN from an empty view, clear_table into the bin.
  add_rostest_gtest(${PROJECT_NAME}_test_sim_scenarios test/sim_scenarios.test test/test_sim_scenarios.cpp)
  target_include_directories(${PROJECT_NAME}_test_sim_scenarios SYSTEM PRIVATE ${pr2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_sim_scenarios pick_executive_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_sim_scenarios ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS}
    ${pr2_sim_bullet_EXPORTED_TARGETS})
endif()
