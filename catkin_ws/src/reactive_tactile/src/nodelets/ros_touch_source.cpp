#include "ros_touch_source.h"

#include <chrono>

namespace reactive_tactile {

RosTouchSource::RosTouchSource(ros::NodeHandle nh, const std::string& topic, size_t max_queue, double max_wall_wait)
    : nh_(nh), max_queue_(max_queue), max_wall_wait_(max_wall_wait) {
  nh_.setCallbackQueue(&queue_);
  // All messages count (the detector debounces over consecutive samples): a deep transport queue.
  sub_ = nh_.subscribe(topic, 100, &RosTouchSource::callback, this, ros::TransportHints().tcpNoDelay());
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

RosTouchSource::~RosTouchSource() {
  spinner_->stop();
  sub_.shutdown();
}

void RosTouchSource::callback(const PressureStateConstPtr& msg) {
  PressureSample s;
  s.stamp = msg->header.stamp.toSec();
  s.left = msg->l_finger_tip;  // copies: the message is shared and never modified
  s.right = msg->r_finger_tip;
  std::lock_guard<std::mutex> lock(mutex_);
  samples_.push_back(std::move(s));
  if (samples_.size() > max_queue_) {
    samples_.pop_front();
    // Between grasps nobody reads the queue and the oldest samples go unnoticed; only a loss while a grasp is
    // reading (a wait within the last second) means the controller falls behind the pads.
    if (std::chrono::steady_clock::now() - last_wait_ < std::chrono::seconds(1))
      ROS_WARN_THROTTLE(5.0, "reactive_grasp: pressure queue over %zu samples during a grasp, dropping the oldest",
                        max_queue_);
  }
  ++received_;
  cv_.notify_all();
}

bool RosTouchSource::waitForSamples(double timeout, std::vector<PressureSample>* samples) {
  const ros::Time ros_start = ros::Time::now();
  const auto wall_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_wall_wait_);
  std::unique_lock<std::mutex> lock(mutex_);
  last_wait_ = std::chrono::steady_clock::now();
  const uint64_t start = received_;
  bool got = false;
  while (ros::ok()) {
    if (received_ > start) {
      got = true;
      break;
    }
    if ((ros::Time::now() - ros_start).toSec() >= timeout || std::chrono::steady_clock::now() >= wall_end) break;
    // Short slices: ROS time may be simulated and advance faster or slower than the wall clock.
    cv_.wait_for(lock, std::chrono::milliseconds(5));
  }
  samples->insert(samples->end(), samples_.begin(), samples_.end());
  samples_.clear();
  return got;
}

void RosTouchSource::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  samples_.clear();
}

uint64_t RosTouchSource::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

}  // namespace reactive_tactile
