cmake_minimum_required(VERSION 3.16)
project(gripper_stereo_driver C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS camera_calibration_parsers camera_info_manager cv_bridge image_geometry roslib diagnostic_updater dynamic_reconfigure image_transport
  message_filters message_generation nodelet pluginlib roscpp sensor_msgs std_msgs stereo_msgs tf2_eigen tf2_ros)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters)

add_message_files(FILES ProjectorState.msg)
add_service_files(FILES SetProjectorMode.srv)
generate_messages(DEPENDENCIES std_msgs)
generate_dynamic_reconfigure_options(cfg/Disparity.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gripper_stereo_driver_core
  CATKIN_DEPENDS dynamic_reconfigure message_runtime nodelet roscpp sensor_msgs std_msgs stereo_msgs
  DEPENDS OpenCV)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core.
add_library(gripper_stereo_driver_core src/stereo_geometry.cpp src/disparity.cpp src/rectifier.cpp src/cloud.cpp
  src/projector_sync.cpp src/stereo_input.cpp)
target_link_libraries(gripper_stereo_driver_core ${OpenCV_LIBRARIES} ${PCL_LIBRARIES})

# ROS layer.
add_library(gripper_stereo_driver_nodelets src/nodelets/common.cpp src/nodelets/projector_sync.cpp
  src/nodelets/stereo_rectify.cpp src/nodelets/stereo_disparity.cpp src/nodelets/stereo_cloud.cpp
  src/nodelets/texture_classifier.cpp src/nodelets/camera_source.cpp src/nodelets/nodelets.cpp)
target_link_libraries(gripper_stereo_driver_nodelets gripper_stereo_driver_core ${catkin_LIBRARIES})
add_dependencies(gripper_stereo_driver_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

install(TARGETS gripper_stereo_driver_core gripper_stereo_driver_nodelets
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
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_stereo_geometry.cpp test/test_disparity.cpp
    test/test_rectifier.cpp test/test_projector_sync.cpp test/test_stereo_input.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core gripper_stereo_driver_core gtest_main)
  add_rostest_gtest(${PROJECT_NAME}_test_replay test/replay_chain.test test/test_replay_chain.cpp)
  target_link_libraries(${PROJECT_NAME}_test_replay ${catkin_LIBRARIES})
  # Benchmark: our chain against Debian's stereo_image_proc on the same frames (scripts/bench runs it); with the
  # tests because stereo_image_proc is a test dependency.
  find_package(benchmark QUIET)
  find_package(stereo_image_proc QUIET)
  if(benchmark_FOUND AND stereo_image_proc_FOUND)
    include_directories(SYSTEM ${stereo_image_proc_INCLUDE_DIRS})
    add_executable(${PROJECT_NAME}_bench bench/bench_chain.cpp)
    target_link_libraries(${PROJECT_NAME}_bench gripper_stereo_driver_nodelets ${stereo_image_proc_LIBRARIES}
      ${catkin_LIBRARIES} benchmark::benchmark)
  endif()
  add_rostest_gtest(${PROJECT_NAME}_test_bad_input test/bad_input.test test/test_bad_input.cpp)
  target_link_libraries(${PROJECT_NAME}_test_bad_input ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
endif()
