#include "cloud_fusion_server.h"

#include "grasp_adjust/prepared_cloud.h"
#include "ros_conversions.h"

#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/MarkerArray.h>

namespace grasp_adjust {

namespace {
Eigen::Vector3d vectorParam(ros::NodeHandle& pnh, const std::string& name, const Eigen::Vector3d& fallback) {
  std::vector<double> v;
  if (!pnh.getParam(name, v)) return fallback;
  if (v.size() != 3) {
    ROS_ERROR("cloud_fusion: ~%s must be a list of 3 numbers; using the default", name.c_str());
    return fallback;
  }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
}  // namespace

CloudFusionServer::CloudFusionServer(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_buffer_, nh) {
  FusionParams p;
  map_frame_ = pnh_.param<std::string>("map_frame", "base_footprint");  // gravity-aligned, as grasp_adjust's
  p.resolution = pnh_.param("resolution", p.resolution);                // m
  p.workspace_min = vectorParam(pnh_, "workspace_min", Eigen::Vector3d(0.0, -0.8, 0.5));  // m, map frame
  p.workspace_max = vectorParam(pnh_, "workspace_max", Eigen::Vector3d(1.4, 0.8, 1.6));
  p.merge_duplicates = pnh_.param("merge_duplicates", true);
  const std::string error = p.validate();
  if (!error.empty()) {
    ROS_ERROR("cloud_fusion: %s; using the defaults", error.c_str());
    p = FusionParams();
  }
  fusion_ = std::make_unique<CloudFusion>(p);
  tf_timeout_ = pnh_.param("tf_timeout", 0.1);              // s to wait for a cloud's transform
  self_frame_ = pnh_.param<std::string>("self_frame", "");  // frame G of the hand; empty: no hand filter
  self_padding_ = pnh_.param("self_padding", 0.01);         // m around the hand model's boxes
  if (!(self_padding_ >= 0) || !std::isfinite(self_padding_)) {
    ROS_ERROR("cloud_fusion: ~self_padding must be a non-negative distance in m; using 0.01");
    self_padding_ = 0.01;
  }
  const std::string model_file = pnh_.param<std::string>("gripper_model", "");  // YAML; empty: design-notes model
  if (!model_file.empty()) {
    try {
      hand_model_ = GripperModel::fromYamlFile(model_file);
    } catch (const std::exception& e) {
      ROS_ERROR("cloud_fusion: %s; keeping the default gripper model", e.what());
    }
  }
  // ~clouds: topics; ~max_ranges: m per topic (the gripper camera is accurate to about 0.6 m, the head's farther).
  std::vector<std::string> topics = {"gripper_stereo/points2"};
  std::vector<double> ranges = {0.6};
  pnh_.getParam("clouds", topics);
  pnh_.getParam("max_ranges", ranges);
  if (ranges.size() != topics.size()) {
    ROS_ERROR("cloud_fusion: ~max_ranges needs one value per ~clouds topic; using 1.0 m for all");
    ranges.assign(topics.size(), 1.0);
  }
  for (size_t i = 0; i < topics.size(); ++i) {
    const double range = ranges[i] > 0 ? ranges[i] : 1.0;
    subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(
        topics[i], 1,
        boost::function<void(const sensor_msgs::PointCloud2ConstPtr&)>(
            [this, range](const sensor_msgs::PointCloud2ConstPtr& c) { onCloud(c, range); })));
  }
  cloud_pub_ = pnh_.advertise<sensor_msgs::PointCloud2>("occupied_cloud", 1);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("occupied_markers", 1);
  reset_srv_ = pnh_.advertiseService("reset", &CloudFusionServer::onReset, this);
  clear_srv_ = pnh_.advertiseService("clear_box", &CloudFusionServer::onClearBox, this);
  save_srv_ = pnh_.advertiseService("save", &CloudFusionServer::onSave, this);
  const double period = pnh_.param("publish_period", 0.5);  // s of wall time between map outputs
  publish_timer_ = nh_.createWallTimer(ros::WallDuration(period > 0 ? period : 0.5),
                                       [this](const ros::WallTimerEvent&) { publish(); });
}

void CloudFusionServer::onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud, double max_range) {
  // Transform from the cloud's frame to @p frame at its stamp; false (logged, throttled) if tf has none.
  auto lookup = [&](const std::string& frame, Eigen::Isometry3f* out) {
    try {
      *out = tf2::transformToEigen(tf_buffer_.lookupTransform(frame, cloud->header.frame_id, cloud->header.stamp,
                                                              ros::Duration(tf_timeout_)))
                 .cast<float>();
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_ERROR_THROTTLE(2.0, "cloud_fusion: cloud from %s skipped, no transform to %s: %s",
                         cloud->header.frame_id.c_str(), frame.c_str(), e.what());
      return false;
    }
  };
  Eigen::Isometry3f map_sensor, hand_sensor = Eigen::Isometry3f::Identity();
  if (!lookup(map_frame_, &map_sensor) || (!self_frame_.empty() && !lookup(self_frame_, &hand_sensor))) return;
  if (!hasXyzFields(*cloud) || cloud->data.size() < static_cast<size_t>(cloud->row_step) * cloud->height) {
    ROS_ERROR_THROTTLE(2.0, "cloud_fusion: cloud from %s skipped: no float32 x, y, z fields or truncated data",
                       cloud->header.frame_id.c_str());
    return;
  }
  thread_local pcl::PointCloud<pcl::PointXYZ> sensor_points;  // reused: clouds of one size allocate nothing
  xyzFromMsg(*cloud, &sensor_points);
  const std::vector<Eigen::Vector3f> points =
      mapPoints(sensor_points, map_sensor, self_frame_.empty() ? nullptr : &hand_model_, hand_sensor,
                static_cast<float>(self_padding_));
  if (points.empty()) {
    ROS_WARN_THROTTLE(5.0, "cloud_fusion: cloud from %s has no finite points", cloud->header.frame_id.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  fusion_->insert(points, map_sensor.translation(), max_range);
  last_origin_ = map_sensor.translation();
  last_stamp_ = cloud->header.stamp;
  dirty_ = true;
}

void CloudFusionServer::publish() {
  if (cloud_pub_.getNumSubscribers() + marker_pub_.getNumSubscribers() == 0) return;
  std::vector<Eigen::Vector3f> centres;
  Eigen::Vector3f origin;
  ros::Time stamp;
  double resolution;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!dirty_) return;
    dirty_ = false;
    centres = fusion_->occupiedCentres();
    origin = last_origin_;
    stamp = last_stamp_;
    resolution = fusion_->params().resolution;
  }
  if (cloud_pub_.getNumSubscribers() > 0) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr xyz(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& c : centres) xyz->push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
    pcl::PointCloud<pcl::Normal> normals;
    if (xyz->size() >= 3) {
      // Normals of the map's surface from the voxel centres' neighbourhood (3 voxels around), facing the sensor.
      pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
      ne.setInputCloud(xyz);
      ne.setRadiusSearch(3 * resolution);
      ne.setViewPoint(origin.x(), origin.y(), origin.z());
      ne.compute(normals);
    }
    pcl::PointCloud<pcl::PointNormal> out;
    out.header.frame_id = map_frame_;
    for (size_t i = 0; i < xyz->size(); ++i) {
      pcl::PointNormal p;
      p.x = (*xyz)[i].x;
      p.y = (*xyz)[i].y;
      p.z = (*xyz)[i].z;
      if (i < normals.size()) {
        p.normal_x = normals[i].normal_x;
        p.normal_y = normals[i].normal_y;
        p.normal_z = normals[i].normal_z;
        p.curvature = normals[i].curvature;
      }
      out.push_back(p);
    }
    sensor_msgs::PointCloud2Ptr msg(new sensor_msgs::PointCloud2);
    pcl::toROSMsg(out, *msg);
    msg->header.frame_id = map_frame_;
    msg->header.stamp = stamp;
    cloud_pub_.publish(msg);
  }
  if (marker_pub_.getNumSubscribers() > 0) {
    visualization_msgs::MarkerArrayPtr markers(new visualization_msgs::MarkerArray);
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.header.stamp = stamp;
    m.ns = "occupied";
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = resolution;
    m.color.r = 0.2f;
    m.color.g = 0.6f;
    m.color.b = 1.0f;
    m.color.a = 0.8f;
    for (const auto& c : centres) {
      geometry_msgs::Point p;
      p.x = c.x();
      p.y = c.y();
      p.z = c.z();
      m.points.push_back(p);
    }
    markers->markers.push_back(m);
    marker_pub_.publish(markers);
  }
}

bool CloudFusionServer::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  fusion_->reset();
  dirty_ = true;
  return true;
}

bool CloudFusionServer::onClearBox(ClearBox::Request& req, ClearBox::Response& res) {
  const Eigen::Vector3f lo(req.min.x, req.min.y, req.min.z), hi(req.max.x, req.max.y, req.max.z);
  if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any()) {
    res.success = false;
    res.message = "min must be finite and below max on every axis";
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  fusion_->clearBox(lo, hi);
  dirty_ = true;
  res.success = true;
  return true;
}

bool CloudFusionServer::onSave(SaveMap::Request& req, SaveMap::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = fusion_->save(req.path, res.message);
  return true;
}

}  // namespace grasp_adjust
