#pragma once

#include <ros/ros.h>

namespace pr2_sim_bullet {

/**
 * @brief Publishes the simulated gripper stereo pair's calibration: `gripper_stereo/left/camera_info` and
 * `gripper_stereo/right/camera_info` at `~rate` Hz, both with the same stamp, in the optical frames.
 */
class CameraInfoPublisher {
 public:
  CameraInfoPublisher(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void tick(const ros::TimerEvent&);
  ros::NodeHandle nh_, pnh_;
  ros::Publisher left_pub_, right_pub_;
  ros::Timer timer_;
  std::string left_frame_, right_frame_;
  double baseline_ = 0.03;
};

}  // namespace pr2_sim_bullet
