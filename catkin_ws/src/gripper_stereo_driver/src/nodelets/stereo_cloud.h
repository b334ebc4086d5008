#pragma once

#include "common.h"
#include "gripper_stereo_driver/cloud.h"

#include <ros/ros.h>
#include <stereo_msgs/DisparityImage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>

namespace gripper_stereo_driver {

/**
 * @brief Disparity to clouds: subscribes `left/image_rect_color` (or `left/image_rect` with `~use_color: false`),
 * `left/camera_info`, `right/camera_info` and `disparity`; publishes `points2` (organised xyz + rgb in the left
 * optical frame, NaN where invalid: the layout of stereo_image_proc's points2) and `points2_cropped` (the points in
 * a box of `~crop_frame`, voxel-filtered, still in the optical frame; only computed while subscribed).
 */
class StereoCloud {
 public:
  StereoCloud(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void connect();
  void process(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& left_info,
               const sensor_msgs::CameraInfoConstPtr& right_info, const stereo_msgs::DisparityImageConstPtr& disparity);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::mutex connect_mutex_, mutex_;
  ros::Publisher cloud_pub_, cropped_pub_;
  SyncedInputs<sensor_msgs::Image, sensor_msgs::CameraInfo, sensor_msgs::CameraInfo, stereo_msgs::DisparityImage>
      inputs_;
  CloudLimits limits_;
  CropBox box_;
  std::string crop_frame_;
  double tf_timeout_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  diagnostic_updater::Updater updater_;
  ros::WallTimer diagnostics_timer_;
  StageHealth health_{"stereo_cloud"};
  int last_valid_ = 0;
};

}  // namespace gripper_stereo_driver
