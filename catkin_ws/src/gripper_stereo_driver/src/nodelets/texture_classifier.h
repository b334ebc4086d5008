#pragma once

#include "gripper_stereo_driver/stereo_geometry.h"

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <mutex>

namespace gripper_stereo_driver {

/**
 * @brief Tags frames of a free-running projector: publishes a ProjectorState (`projector_state`) per image of
 * `image` with `lit` from texture energy. Subscribes to the image only while the state has subscribers.
 */
class TextureClassifier {
 public:
  TextureClassifier(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void connect();
  void callback(const sensor_msgs::ImageConstPtr& image);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber sub_;
  ros::Publisher pub_;
  std::mutex mutex_;
  ProjectorClassifier classifier_;
};

}  // namespace gripper_stereo_driver
