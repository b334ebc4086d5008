#pragma once

#include "common.h"
#include "gripper_stereo_driver/DisparityConfig.h"
#include "gripper_stereo_driver/disparity.h"

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>

namespace gripper_stereo_driver {

/**
 * @brief Disparity of a rectified pair: subscribes `left/image_rect`, `left/camera_info`, `right/image_rect`,
 * `right/camera_info`, publishes `disparity` (stereo_msgs/DisparityImage, 32FC1 px, invalid pixels -1). Parameters
 * and dynamic_reconfigure as stereo_image_proc's disparity nodelet (cfg/Disparity.cfg), near-field defaults.
 */
class StereoDisparity {
 public:
  StereoDisparity(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void connect();
  void process(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
               const sensor_msgs::ImageConstPtr& right, const sensor_msgs::CameraInfoConstPtr& right_info);
  void reconfigure(DisparityConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::mutex connect_mutex_, mutex_;
  ros::Publisher pub_;
  SyncedInputs<sensor_msgs::Image, sensor_msgs::CameraInfo, sensor_msgs::Image, sensor_msgs::CameraInfo> inputs_;
  DisparityMatcher matcher_;
  std::unique_ptr<dynamic_reconfigure::Server<DisparityConfig>> reconfigure_server_;
  boost::recursive_mutex reconfigure_mutex_;
  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;
  StageHealth health_{"stereo_disparity"};
  double last_match_ms_ = 0;
};

}  // namespace gripper_stereo_driver
