#include "stereo_rectify.h"

#include <sensor_msgs/image_encodings.h>

namespace gripper_stereo_driver {

StereoRectify::StereoRectify(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      inputs_(nh, {"left/image_raw", "left/camera_info", "right/image_raw", "right/camera_info"},
              checkedParam(
                  pnh, "queue_size", 5, [](int q) { return q > 0; }, "positive"),
              // s: stamps of one pair must agree; the cameras and the simulator stamp both images identically
              checkedParam(
                  pnh, "max_stamp_difference", 0.001, [](double d) { return d >= 0; }, ">= 0"),
              "stereo_rectify",
              [this](const auto& l, const auto& li, const auto& r, const auto& ri) { process(l, li, r, ri); }),
      updater_(nh, pnh) {
  updater_.setHardwareID("gripper stereo (" + nh.resolveName("left") + ", " + nh.resolveName("right") + ")");
  updater_.add("rectify", this, &StereoRectify::diagnose);
  diagnostics_timer_ = startDiagnostics(nh_, updater_);
  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(connect_mutex_);
  left_pub_ = nh_.advertise<sensor_msgs::Image>("left/image_rect", 2, status, status);
  right_pub_ = nh_.advertise<sensor_msgs::Image>("right/image_rect", 2, status, status);
  colour_pub_ = nh_.advertise<sensor_msgs::Image>("left/image_rect_color", 2, status, status);
}

void StereoRectify::connect() {
  std::lock_guard<std::mutex> lock(connect_mutex_);
  if (left_pub_.getNumSubscribers() + right_pub_.getNumSubscribers() + colour_pub_.getNumSubscribers() == 0) {
    inputs_.unsubscribe();
  } else {
    inputs_.subscribe();
  }
}

void StereoRectify::process(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
                            const sensor_msgs::ImageConstPtr& right,
                            const sensor_msgs::CameraInfoConstPtr& right_info) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (left->width != right->width || left->height != right->height) {
    health_.fail(nh_, "left and right images differ in size (" + std::to_string(left->width) + "x" +
                          std::to_string(left->height) + " vs " + std::to_string(right->width) + "x" +
                          std::to_string(right->height) + ")");
    return;
  }
  if (left->encoding != right->encoding) {
    health_.fail(nh_, "left and right encodings differ ('" + left->encoding + "' vs '" + right->encoding + "')");
    return;
  }
  const RawEncoding encoding = parseEncoding(left->encoding);
  if (encoding == RawEncoding::kUnsupported) {
    health_.fail(nh_, "unsupported encoding '" + left->encoding + "' (mono8, bgr8, rgb8 or bayer_*8)");
    return;
  }
  const sensor_msgs::CameraInfoConstPtr infos[2] = {left_info, right_info};
  const sensor_msgs::ImageConstPtr images[2] = {left, right};
  for (int k = 0; k < 2; ++k) {
    const char* side = k == 0 ? "left" : "right";
    std::string error;
    if (!rectifiers_[k].setCalibration(toCalibration(*infos[k]), error)) {
      health_.fail(nh_, std::string(side) + " camera_info: " + error);
      return;
    }
    if (infos[k]->width != images[k]->width || infos[k]->height != images[k]->height) {
      health_.fail(nh_, std::string(side) + " image size differs from its camera_info's");
      return;
    }
  }
  const bool want_colour = colour_pub_.getNumSubscribers() > 0;
  const bool want_mono[2] = {left_pub_.getNumSubscribers() > 0, right_pub_.getNumSubscribers() > 0};
  for (int k = 0; k < 2; ++k) {
    const bool colour = k == 0 && want_colour;
    if (!want_mono[k] && !colour) continue;
    std::string error;
    const cv::Mat raw = viewOf(*images[k], error);
    cv::Mat mono, bgr;
    if (raw.empty() || !debayer(raw, encoding, mono, colour ? &bgr : nullptr, error)) {
      health_.fail(nh_, std::string(k == 0 ? "left" : "right") + " image: " + error);
      return;
    }
    if (want_mono[k]) {
      cv::Mat out;
      sensor_msgs::ImagePtr msg =
          newImage(images[k]->header, sensor_msgs::image_encodings::MONO8, mono.rows, mono.cols, CV_8UC1, out);
      rectifiers_[k].rectify(mono, out);
      (k == 0 ? left_pub_ : right_pub_).publish(msg);
    }
    if (colour) {
      cv::Mat out;
      sensor_msgs::ImagePtr msg =
          newImage(images[k]->header, sensor_msgs::image_encodings::BGR8, bgr.rows, bgr.cols, CV_8UC3, out);
      rectifiers_[k].rectify(bgr, out);
      colour_pub_.publish(msg);
    }
  }
  health_.succeeded();
}

void StereoRectify::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  health_.report(stat, "rectifying");
  inputs_.report(stat);
  stat.add("map builds (left)", rectifiers_[0].mapBuilds());
  stat.add("map builds (right)", rectifiers_[1].mapBuilds());
}

}  // namespace gripper_stereo_driver
