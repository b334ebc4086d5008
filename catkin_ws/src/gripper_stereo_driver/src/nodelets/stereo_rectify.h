#pragma once

#include "common.h"
#include "gripper_stereo_driver/rectifier.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <mutex>

namespace gripper_stereo_driver {

/**
 * @brief Debayers, undistorts and rectifies both images of a pair.
 *
 * Subscribes `left/image_raw`, `left/camera_info`, `right/image_raw`, `right/camera_info` (stamps must agree) and
 * publishes `left/image_rect`, `right/image_rect` (mono8) and `left/image_rect_color` (bgr8, only computed while
 * subscribed), one fresh message per publish with the input's header. Maps are built once per calibration.
 * Inputs are subscribed only while an output has subscribers.
 */
class StereoRectify {
 public:
  StereoRectify(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void connect();
  void process(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
               const sensor_msgs::ImageConstPtr& right, const sensor_msgs::CameraInfoConstPtr& right_info);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::mutex connect_mutex_, mutex_;
  ros::Publisher left_pub_, right_pub_, colour_pub_;
  SyncedInputs<sensor_msgs::Image, sensor_msgs::CameraInfo, sensor_msgs::Image, sensor_msgs::CameraInfo> inputs_;
  Rectifier rectifiers_[2];
  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;
  StageHealth health_{"stereo_rectify"};
};

}  // namespace gripper_stereo_driver
