cmake_minimum_required(VERSION 3.16)
project(grasp_adjust)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Warnings are errors for our own code; dependencies come in as SYSTEM includes.
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  actionlib actionlib_msgs diagnostic_updater dynamic_reconfigure geometry_msgs message_generation nodelet
  pcl_conversions pluginlib roscpp sensor_msgs std_msgs tf2 std_srvs tf2_eigen tf2_geometry_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(PCL 1.10 REQUIRED COMPONENTS common features filters octree kdtree search)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)

add_message_files(FILES GraspFeatures.msg GraspCandidate.msg)
add_service_files(FILES ScoreGrasp.srv ClearBox.srv SaveMap.srv)
add_action_files(FILES AdjustGrasp.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs sensor_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/AdjustGrasp.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES grasp_adjust_core grasp_adjust_fusion
  CATKIN_DEPENDS actionlib actionlib_msgs dynamic_reconfigure geometry_msgs message_runtime nodelet roscpp sensor_msgs
    std_msgs std_srvs visualization_msgs
  DEPENDS EIGEN3 OCTOMAP PCL YAML_CPP)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core: box model, features, evaluators, search.
add_library(grasp_adjust_core
  src/cell_grid.cpp src/gripper_model.cpp src/prepared_cloud.cpp src/grasp_evaluator.cpp src/grasp_search.cpp)
target_link_libraries(grasp_adjust_core ${PCL_LIBRARIES} yaml-cpp)
# Cloud fusion in an OctoMap (its own library: the search does not need OctoMap).
add_library(grasp_adjust_fusion src/cloud_fusion.cpp)
target_include_directories(grasp_adjust_fusion SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(grasp_adjust_fusion grasp_adjust_core ${OCTOMAP_LIBRARIES})  # mapPoints uses removeHandPoints
# No FMA contraction: the fast and brute-force evaluators must round alike (they are compared bit for bit).
target_compile_options(grasp_adjust_core PRIVATE -ffp-contract=off)

# Thin ROS layer.
# Message conversions shared by the search and fusion nodelets.
add_library(grasp_adjust_ros src/nodelets/ros_conversions.cpp)
target_link_libraries(grasp_adjust_ros grasp_adjust_core ${catkin_LIBRARIES})
add_dependencies(grasp_adjust_ros ${PROJECT_NAME}_generate_messages_cpp)
add_library(grasp_adjust_nodelets src/nodelets/adjust_grasp_server.cpp src/nodelets/adjust_grasp_nodelet.cpp)
target_link_libraries(grasp_adjust_nodelets grasp_adjust_ros grasp_adjust_core ${catkin_LIBRARIES})
add_library(grasp_adjust_fusion_nodelets src/nodelets/cloud_fusion_server.cpp src/nodelets/cloud_fusion_nodelet.cpp)
target_link_libraries(grasp_adjust_fusion_nodelets grasp_adjust_ros grasp_adjust_fusion grasp_adjust_core
  ${PCL_LIBRARIES} ${catkin_LIBRARIES})
add_dependencies(grasp_adjust_fusion_nodelets ${PROJECT_NAME}_generate_messages_cpp)
add_dependencies(grasp_adjust_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

add_executable(adjust_grasp_node src/nodelets/adjust_grasp_node.cpp)
target_link_libraries(adjust_grasp_node grasp_adjust_nodelets ${catkin_LIBRARIES})

install(TARGETS grasp_adjust_core grasp_adjust_fusion grasp_adjust_ros grasp_adjust_fusion_nodelets grasp_adjust_nodelets
  adjust_grasp_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Test scene generator shared by the unit tests and the benchmarks.
add_library(grasp_adjust_testing STATIC EXCLUDE_FROM_ALL test/synthetic_scene.cpp)
target_link_libraries(grasp_adjust_testing ${PCL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_gripper_model.cpp test/test_features.cpp
    test/test_search.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core grasp_adjust_core grasp_adjust_testing gtest_main)
  target_compile_definitions(${PROJECT_NAME}_test_core PRIVATE TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  catkin_add_gtest(${PROJECT_NAME}_test_ros_conversions test/test_ros_conversions.cpp)
  target_link_libraries(${PROJECT_NAME}_test_ros_conversions grasp_adjust_ros gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_test_fusion test/test_cloud_fusion.cpp)
  target_link_libraries(${PROJECT_NAME}_test_fusion grasp_adjust_fusion gtest_main)
  add_rostest_gtest(${PROJECT_NAME}_test_cloud_fusion_node test/cloud_fusion.test test/test_cloud_fusion_node.cpp)
  target_link_libraries(${PROJECT_NAME}_test_cloud_fusion_node ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_cloud_fusion_node ${PROJECT_NAME}_generate_messages_cpp)
  # Fusion on the simulator's clouds (the simulator does not depend on this package: no cycle).
  find_package(pr2_sim_bullet REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_test_fusion_sim test/fusion_sim.test test/test_fusion_sim.cpp)
  target_include_directories(${PROJECT_NAME}_test_fusion_sim SYSTEM PRIVATE ${pr2_sim_bullet_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_fusion_sim grasp_adjust_core ${catkin_LIBRARIES})
  add_rostest_gtest(${PROJECT_NAME}_test_action_server test/action_server.test test/test_action_server.cpp)
  target_link_libraries(${PROJECT_NAME}_test_action_server grasp_adjust_testing ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_action_server ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/nodelet_diagnostics.test)
endif()

# Benchmarks (Google Benchmark); built with the workspace, run by scripts/bench.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_bench bench/bench_search.cpp)
  target_link_libraries(${PROJECT_NAME}_bench grasp_adjust_core grasp_adjust_testing benchmark::benchmark)
  add_executable(${PROJECT_NAME}_fusion_bench bench/bench_fusion.cpp)
  target_link_libraries(${PROJECT_NAME}_fusion_bench grasp_adjust_fusion grasp_adjust_testing benchmark::benchmark)
endif()
