#pragma once

#include "reactive_tactile/PressureState.h"

#include <ros/ros.h>

#include <mutex>

namespace reactive_tactile {

/**
 * @brief Draws every fingertip cell at its place, coloured by pressure, as a MarkerArray (`~markers`).
 *
 * Subscribes to `pressure` only while `~markers` has subscribers. The baseline of each cell is its minimum over
 * the readings seen since the last reset, so drift does not paint untouched cells.
 */
class PressureMarkers {
 public:
  PressureMarkers(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void connect();
  void callback(const PressureStateConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber sub_;
  ros::Publisher pub_;
  std::mutex mutex_;
  std::string left_frame_, right_frame_;
  double full_scale_newtons_ = 5.0;
  bool have_baseline_ = false;
  std::array<std::array<int, 22>, 2> baseline_{};
};

}  // namespace reactive_tactile
