#include "stereo_disparity.h"

#include "gripper_stereo_driver/cloud.h"

#include <sensor_msgs/image_encodings.h>
#include <stereo_msgs/DisparityImage.h>

namespace gripper_stereo_driver {

StereoDisparity::StereoDisparity(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      inputs_(nh, {"left/image_rect", "left/camera_info", "right/image_rect", "right/camera_info"},
              checkedParam(
                  pnh, "queue_size", 5, [](int q) { return q > 0; }, "positive"),
              checkedParam(
                  pnh, "max_stamp_difference", 0.001, [](double d) { return d >= 0; }, ">= 0"),
              "stereo_disparity",
              [this](const auto& l, const auto& li, const auto& r, const auto& ri) { process(l, li, r, ri); }),
      updater_(nh, pnh) {
  updater_.setHardwareID("gripper stereo");
  updater_.add("disparity", this, &StereoDisparity::diagnose);
  diagnostics_timer_ = startDiagnostics(nh_, updater_);
  // The server reads the private parameters (launch-file values) and calls reconfigure() once with them.
  reconfigure_server_ = std::make_unique<dynamic_reconfigure::Server<DisparityConfig>>(reconfigure_mutex_, pnh_);
  reconfigure_server_->setCallback([this](DisparityConfig& c, uint32_t level) { reconfigure(c, level); });
  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(connect_mutex_);
  pub_ = nh_.advertise<stereo_msgs::DisparityImage>("disparity", 2, status, status);
}

void StereoDisparity::connect() {
  std::lock_guard<std::mutex> lock(connect_mutex_);
  if (pub_.getNumSubscribers() == 0) {
    inputs_.unsubscribe();
  } else {
    inputs_.subscribe();
  }
}

void StereoDisparity::reconfigure(DisparityConfig& c, uint32_t) {
  DisparityParams p;
  p.stereo_algorithm = c.stereo_algorithm;
  p.prefilter_size = c.prefilter_size | 1;  // odd sizes only, as stereo_image_proc rounds them
  p.prefilter_cap = c.prefilter_cap;
  p.correlation_window_size = c.correlation_window_size | 1;
  p.min_disparity = c.min_disparity;
  p.disparity_range = (c.disparity_range + 15) / 16 * 16;  // OpenCV needs a multiple of 16
  p.uniqueness_ratio = c.uniqueness_ratio;
  p.texture_threshold = c.texture_threshold;
  p.speckle_size = c.speckle_size;
  p.speckle_range = c.speckle_range;
  p.fullDP = c.fullDP;
  p.P1 = c.P1;
  p.P2 = c.P2;
  p.disp12MaxDiff = c.disp12MaxDiff;
  p.fast_block_matching = c.fast_block_matching;
  p.threads = c.threads;
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = p.validate();
  if (!error.empty()) {
    ROS_ERROR("stereo_disparity: rejected parameters (%s); keeping the previous ones", error.c_str());
    return;
  }
  matcher_.setParams(p);
  c.prefilter_size = p.prefilter_size;
  c.correlation_window_size = p.correlation_window_size;
  c.disparity_range = p.disparity_range;
}

void StereoDisparity::process(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
                              const sensor_msgs::ImageConstPtr& right,
                              const sensor_msgs::CameraInfoConstPtr& right_info) {
  std::lock_guard<std::mutex> lock(mutex_);
  namespace enc = sensor_msgs::image_encodings;
  if (left->encoding != enc::MONO8 || right->encoding != enc::MONO8) {
    health_.fail(nh_, "rectified images must be mono8, not '" + left->encoding + "' / '" + right->encoding + "'");
    return;
  }
  StereoCalibration stereo;
  try {
    stereo = StereoCalibration::fromPair(toCalibration(*left_info), toCalibration(*right_info));
  } catch (const std::invalid_argument& e) {
    health_.fail(nh_, e.what());
    return;
  }
  std::string error;
  const cv::Mat l = viewOf(*left, error), r = viewOf(*right, error);
  if (l.empty() || r.empty()) {
    health_.fail(nh_, error);
    return;
  }
  cv::Mat fixed;
  const ros::WallTime start = ros::WallTime::now();
  try {
    matcher_.compute(l, r, fixed);
  } catch (const std::invalid_argument& e) {
    health_.fail(nh_, e.what());
    return;
  }
  stereo_msgs::DisparityImagePtr msg(new stereo_msgs::DisparityImage);
  msg->header = left->header;
  cv::Mat out;
  initImage(msg->image, left->header, enc::TYPE_32FC1, fixed.rows, fixed.cols, CV_32FC1, out);
  disparityToFloat(fixed, matcher_.invalidValue(), out);
  last_match_ms_ = (ros::WallTime::now() - start).toSec() * 1e3;
  const DisparityParams& p = matcher_.params();
  msg->f = static_cast<float>(stereo.fx);
  msg->T = static_cast<float>(stereo.baseline);
  msg->min_disparity = static_cast<float>(p.min_disparity);
  msg->max_disparity = static_cast<float>(p.min_disparity + p.disparity_range - 1);
  msg->delta_d = 1.0f / 16;
  // Columns left of this see no match in the right image for the largest disparity; rows lose half a window.
  const int border = p.correlation_window_size / 2;
  msg->valid_window.x_offset = static_cast<uint32_t>(border + std::max(0, p.min_disparity));
  msg->valid_window.y_offset = static_cast<uint32_t>(border);
  msg->valid_window.width = static_cast<uint32_t>(std::max(0, fixed.cols - 2 * border - std::max(0, p.min_disparity)));
  msg->valid_window.height = static_cast<uint32_t>(std::max(0, fixed.rows - 2 * border));
  pub_.publish(msg);
  health_.succeeded();
}

void StereoDisparity::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  health_.report(stat, "matching");
  inputs_.report(stat);
  stat.add("matcher", matcher_.usesFastPath() ? "fast block matching (AVX2)" : "OpenCV");
  stat.add("last match (ms)", last_match_ms_);
}

}  // namespace gripper_stereo_driver
