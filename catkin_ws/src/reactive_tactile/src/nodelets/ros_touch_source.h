/**
 * @file ros_touch_source.h
 * @brief TouchSource fed by a reactive_tactile/PressureState subscriber: a bounded queue and a condition variable.
 */
#pragma once

#include "reactive_tactile/PressureState.h"
#include "reactive_tactile/reactive_grasp.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace reactive_tactile {

/**
 * @brief Queues every PressureState received on @p topic (its own callback queue and spinner thread, so a blocked
 * owner does not starve it) and hands them to the state machine, oldest first. Messages are passed on unchecked:
 * the ContactDetector judges cell counts, all-zero pads and stamps, so a bad message becomes BAD_PRESSURE_DATA.
 */
class RosTouchSource : public TouchSource {
 public:
  /**
   * @param max_queue samples kept between two waits; older ones are dropped (with a throttled warning), which the
   *        state machine never causes (it waits every few samples) unless it stalls.
   * @param max_wall_wait the longest wall-clock wait of one waitForSamples(), whatever the ROS clock does: with
   *        simulated time a stopped /clock would otherwise block for ever.
   */
  RosTouchSource(ros::NodeHandle nh, const std::string& topic, size_t max_queue = 500, double max_wall_wait = 5.0);
  ~RosTouchSource() override;

  /**
   * @brief Blocks until a message arrives that was received after this call began, or until @p timeout seconds of
   * ROS time (simulated time under use_sim_time) or max_wall_wait wall seconds have passed.
   */
  bool waitForSamples(double timeout, std::vector<PressureSample>* samples) override;
  /// Drops queued samples (before a new goal: samples from before it are not part of its stream).
  void clear();
  /// Messages received so far.
  uint64_t received() const;

 private:
  void callback(const PressureStateConstPtr& msg);

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::Subscriber sub_;
  const size_t max_queue_;
  const double max_wall_wait_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<PressureSample> samples_;
  uint64_t received_ = 0;
  std::chrono::steady_clock::time_point last_wait_{};  ///< last waitForSamples call (a grasp is reading)
};

}  // namespace reactive_tactile
