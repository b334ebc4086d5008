#pragma once

#include "grasp_adjust/ClearBox.h"
#include "grasp_adjust/SaveMap.h"
#include "grasp_adjust/cloud_fusion.h"
#include "grasp_adjust/gripper_model.h"

#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace grasp_adjust {

/**
 * @brief Fuses any number of clouds into one OctoMap (CloudFusion) in `~map_frame`, each inserted from its sensor
 * origin (the cloud frame's origin from tf) with its own maximum range.
 *
 * Subscribes to every topic of `~clouds` (always: the map must see every view, so this node is not lazy);
 * publishes `~occupied_cloud` (PointCloud2 of occupied voxel centres with normals estimated from the map, oriented
 * towards the last sensor: grasp_adjust's input) and `~occupied_markers` (MarkerArray, one cube list) at most every
 * `~publish_period` and only while subscribed; services `~reset`, `~clear_box`, `~save`. With `~self_frame` set
 * (frame G of the hand carrying a camera), points inside the hand's box model (`~gripper_model`, padded by
 * `~self_padding`) are dropped from every cloud first: the fingers a gripper camera sees would otherwise stay in
 * the map as obstacles wherever the hand has looked from.
 */
class CloudFusionServer {
 public:
  CloudFusionServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud, double max_range);
  void publish();
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onClearBox(ClearBox::Request& req, ClearBox::Response& res);
  bool onSave(SaveMap::Request& req, SaveMap::Response& res);

  ros::NodeHandle nh_, pnh_;
  std::string map_frame_;
  std::string self_frame_;  ///< empty: no hand filter
  double self_padding_ = 0.01;
  GripperModel hand_model_;
  double tf_timeout_ = 0.1;
  std::mutex mutex_;
  std::unique_ptr<CloudFusion> fusion_;
  Eigen::Vector3f last_origin_ = Eigen::Vector3f::Zero();
  bool dirty_ = false;
  ros::Time last_stamp_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher cloud_pub_, marker_pub_;
  ros::ServiceServer reset_srv_, clear_srv_, save_srv_;
  ros::WallTimer publish_timer_;
};

}  // namespace grasp_adjust
