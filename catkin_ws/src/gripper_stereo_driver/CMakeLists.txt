cmake_minimum_required(VERSION 3.16)
project(gripper_stereo_driver)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS cv_bridge message_generation nodelet pluginlib roscpp sensor_msgs std_msgs)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_message_files(FILES ProjectorState.msg)
add_service_files(FILES SetProjectorMode.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gripper_stereo_driver_core
  CATKIN_DEPENDS message_runtime nodelet roscpp sensor_msgs std_msgs
  DEPENDS OpenCV)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core.
add_library(gripper_stereo_driver_core src/stereo_geometry.cpp)
target_link_libraries(gripper_stereo_driver_core ${OpenCV_LIBRARIES})

# ROS layer.
add_library(gripper_stereo_driver_nodelets src/nodelets/texture_classifier.cpp
  src/nodelets/texture_classifier_nodelet.cpp)
target_link_libraries(gripper_stereo_driver_nodelets gripper_stereo_driver_core ${catkin_LIBRARIES})
add_dependencies(gripper_stereo_driver_nodelets ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS gripper_stereo_driver_core gripper_stereo_driver_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(${PROJECT_NAME}_test_core test/test_stereo_geometry.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core gripper_stereo_driver_core gtest_main)
endif()
