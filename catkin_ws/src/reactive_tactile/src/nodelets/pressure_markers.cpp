#include "pressure_markers.h"

#include "reactive_tactile/fingertip_layout.h"

#include <visualization_msgs/MarkerArray.h>

#include <algorithm>

namespace reactive_tactile {

PressureMarkers::PressureMarkers(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  pnh_.param<std::string>("left_frame", left_frame_, "l_gripper_l_finger_tip_link");
  pnh_.param<std::string>("right_frame", right_frame_, "l_gripper_r_finger_tip_link");
  pnh_.param("full_scale", full_scale_newtons_, 5.0);  // N drawn fully red
  if (!(full_scale_newtons_ > 0)) {
    ROS_ERROR("~full_scale must be positive (N), not %f; using 5", full_scale_newtons_);
    full_scale_newtons_ = 5.0;
  }
  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(mutex_);
  pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, status, status);
}

void PressureMarkers::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pub_.getNumSubscribers() == 0) {
    sub_.shutdown();
  } else if (!sub_) {
    sub_ = nh_.subscribe("pressure", 1, &PressureMarkers::callback, this);
  }
}

void PressureMarkers::callback(const PressureStateConstPtr& msg) {
  if (msg->l_finger_tip.size() != kCellsPerFinger || msg->r_finger_tip.size() != kCellsPerFinger) {
    ROS_ERROR_THROTTLE(2.0, "pressure: expected %d cells per fingertip, got %zu (left) and %zu (right)",
                       kCellsPerFinger, msg->l_finger_tip.size(), msg->r_finger_tip.size());
    return;
  }
  const std::vector<int16_t>* readings[2] = {&msg->l_finger_tip, &msg->r_finger_tip};
  std::array<std::array<int, 22>, 2> base;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int f = 0; f < 2; ++f) {
      for (int i = 0; i < kCellsPerFinger; ++i) {
        const int v = (*readings[f])[i];
        baseline_[f][i] = have_baseline_ ? std::min(baseline_[f][i], v) : v;
      }
    }
    have_baseline_ = true;
    base = baseline_;
  }
  visualization_msgs::MarkerArray array;
  for (int f = 0; f < 2; ++f) {
    const FingertipLayout& layout = FingertipLayout::get(f == 0 ? Finger::kLeft : Finger::kRight);
    for (const Cell& cell : layout.cells()) {
      visualization_msgs::Marker m;
      m.header.stamp = msg->header.stamp;
      m.header.frame_id = f == 0 ? left_frame_ : right_frame_;
      m.ns = f == 0 ? "left" : "right";
      m.id = cell.index;
      m.type = visualization_msgs::Marker::CUBE;
      m.pose.position.x = cell.centre.x();
      m.pose.position.y = cell.centre.y();
      m.pose.position.z = cell.centre.z();
      m.pose.orientation.w = 1.0;
      const Eigen::Vector3f box = cell.boxSize(0.001f);
      m.scale.x = box.x();
      m.scale.y = box.y();
      m.scale.z = box.z();
      const double level = std::clamp(
          layout.toNewtons(cell.index, (*readings[f])[cell.index] - base[f][cell.index]) / full_scale_newtons_, 0.0,
          1.0);
      m.color.r = static_cast<float>(level);
      m.color.g = 0.2f;
      m.color.b = static_cast<float>(1.0 - level);
      m.color.a = 1.0f;
      array.markers.push_back(m);
    }
  }
  pub_.publish(array);
}

}  // namespace reactive_tactile
