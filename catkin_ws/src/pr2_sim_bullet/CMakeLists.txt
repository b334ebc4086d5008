cmake_minimum_required(VERSION 3.16)
project(pr2_sim_bullet)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs gripper_stereo_driver message_generation nodelet
  pluginlib reactive_tactile rosgraph_msgs roscpp roslib sensor_msgs std_srvs tf2_ros)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
# Debian's BulletConfig.cmake gives relative paths; its pkg-config file is complete.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)
find_package(urdfdom REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(assimp REQUIRED)
# Headless OpenGL: OSMesa on Mesa's llvmpipe (no GPU, no display).
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

add_service_files(FILES LoadScene.srv GetObjectPoses.srv)
generate_messages(DEPENDENCIES geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES pr2_sim_bullet_core
  CATKIN_DEPENDS actionlib geometry_msgs gripper_stereo_driver message_runtime nodelet reactive_tactile rosgraph_msgs roscpp sensor_msgs
    std_srvs
  DEPENDS EIGEN3 YAML_CPP OpenCV)  # Bullet stays private: world.h hides it behind a pimpl

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS}
  ${OpenCV_INCLUDE_DIRS})

# ROS-free core.
add_library(pr2_sim_bullet_core src/camera_model.cpp src/scene.cpp src/scene_generator.cpp src/world.cpp
  src/hand.cpp src/urdf_loader.cpp src/pressure_model.cpp src/renderer.cpp src/bilinear_remap.cpp src/stereo_rig.cpp
  src/mesh_loader.cpp)
# HACD (Bullet extras): convex decomposition of mesh objects.
find_library(HACD_LIBRARY HACD REQUIRED)
target_link_libraries(pr2_sim_bullet_core ${HACD_LIBRARY} ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES} ${OpenCV_LIBRARIES} ${OSMESA_LIBRARY}
  assimp::assimp
  ${catkin_LIBRARIES} yaml-cpp)

# Scene file generator (ROS-free tool).
add_executable(generate_scene src/tools/generate_scene.cpp)
target_link_libraries(generate_scene pr2_sim_bullet_core)

# ROS layer.
add_library(pr2_sim_bullet_nodelets src/nodelets/simulator.cpp src/nodelets/simulator_nodelet.cpp)
target_link_libraries(pr2_sim_bullet_nodelets pr2_sim_bullet_core ${catkin_LIBRARIES})
add_dependencies(pr2_sim_bullet_nodelets ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
add_executable(grasp_demo src/nodelets/grasp_demo_node.cpp)
target_link_libraries(grasp_demo ${catkin_LIBRARIES})
add_dependencies(grasp_demo ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

install(TARGETS pr2_sim_bullet_core pr2_sim_bullet_nodelets generate_scene grasp_demo
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch scenes urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  find_package(OpenCV REQUIRED COMPONENTS core calib3d imgproc)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_camera_model.cpp test/test_scene.cpp
    test/test_scene_generator.cpp test/test_gripper.cpp test/test_renderer.cpp)
  target_compile_definitions(${PROJECT_NAME}_test_core PRIVATE SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
    URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/urdf")
  target_include_directories(${PROJECT_NAME}_test_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_core pr2_sim_bullet_core ${OpenCV_LIBRARIES} gtest_main)
  add_rostest(test/sim_hz.test)
  add_rostest_gtest(${PROJECT_NAME}_test_simulator test/simulator_api.test test/test_simulator.cpp)
  target_link_libraries(${PROJECT_NAME}_test_simulator ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_simulator ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(${PROJECT_NAME}_test_stereo_cloud test/stereo_image_proc.test test/test_stereo_cloud.cpp)
  target_link_libraries(${PROJECT_NAME}_test_stereo_cloud pr2_sim_bullet_core ${catkin_LIBRARIES})
  # gripper_stereo_driver's chain on simulated frames (it cannot depend on the simulator, so its rostest lives here)
  add_rostest_gtest(${PROJECT_NAME}_test_gripper_stereo test/gripper_stereo_chain.test test/test_gripper_stereo.cpp)
  target_link_libraries(${PROJECT_NAME}_test_gripper_stereo pr2_sim_bullet_core ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_gripper_stereo ${PROJECT_NAME}_generate_messages_cpp)
  # reactive_tactile's reactive grasp against the plain grasp, seeded trials (it cannot depend on the simulator)
  add_rostest_gtest(${PROJECT_NAME}_test_reactive_grasp_trials test/reactive_grasp_trials.test
    test/test_reactive_grasp_trials.cpp)
  target_link_libraries(${PROJECT_NAME}_test_reactive_grasp_trials ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test_reactive_grasp_trials ${PROJECT_NAME}_generate_messages_cpp
    ${catkin_EXPORTED_TARGETS})
endif()

# Benchmarks (Google Benchmark); built with the workspace, run by scripts/bench.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_bench bench/bench_physics.cpp)
  target_compile_definitions(${PROJECT_NAME}_bench PRIVATE URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/urdf")
  target_link_libraries(${PROJECT_NAME}_bench pr2_sim_bullet_core benchmark::benchmark)
endif()
