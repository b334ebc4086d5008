#include "ros_conversions.h"

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>

namespace grasp_adjust {

bool hasXyzFields(const sensor_msgs::PointCloud2& cloud) {
  int found = 0;
  for (const auto& f : cloud.fields) {
    if ((f.name == "x" || f.name == "y" || f.name == "z") && f.datatype == sensor_msgs::PointField::FLOAT32) ++found;
  }
  return found == 3;
}

void xyzFromMsg(const sensor_msgs::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>* out) {
  out->header.frame_id = msg.header.frame_id;
  out->header.stamp = pcl_conversions::toPCL(msg.header.stamp);
  out->resize(static_cast<size_t>(msg.width) * msg.height);
  out->width = msg.width;
  out->height = msg.height;
  bool dense = true;
  size_t i = 0;
  for (sensor_msgs::PointCloud2ConstIterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z"); x != x.end();
       ++x, ++y, ++z, ++i) {
    pcl::PointXYZ& p = (*out)[i];
    p.x = *x;
    p.y = *y;
    p.z = *z;
    dense = dense && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }
  out->is_dense = dense;
}

std::string poseFromMsg(const geometry_msgs::Pose& msg, Eigen::Isometry3d& out, double tolerance) {
  const auto& q = msg.orientation;
  const auto& p = msg.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
      !std::isfinite(q.z) || !std::isfinite(q.w)) {
    return "pose has non-finite values";
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::abs(norm - 1.0) > tolerance) {
    return "orientation quaternion is not normalised (norm " + std::to_string(norm) + "); normalise it before sending";
  }
  tf2::fromMsg(msg, out);
  return {};
}

GraspCandidate candidateToMsg(const GraspResult& r, double cost, const std::string& frame_id, const ros::Time& stamp) {
  GraspCandidate c;
  c.pose.header.frame_id = frame_id;
  c.pose.header.stamp = stamp;
  c.pose.pose = tf2::toMsg(r.pose);
  c.cost = cost;
  c.gripper_opening = r.features.opening;
  const auto& v = r.features.value;
  c.features.point_cost = v[kPointCost];
  c.features.normals = v[kNormals];
  c.features.symmetry = v[kSymmetry];
  c.features.centroid_error = v[kCentroidError];
  c.features.collision_count = v[kCollisionCount];
  c.features.translation_cost = v[kTranslationCost];
  c.features.rotation_cost = v[kRotationCost];
  c.features.target_points = r.features.target_points;
  c.features.space_points = r.features.space_points;
  c.features.collision_points = r.features.collision_points;
  c.features.table_penetration = r.features.table_penetration;
  return c;
}

visualization_msgs::MarkerArray resultMarkers(const GripperModel& model, const std::vector<GraspResult>& results,
                                              const std::string& frame_id, const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (size_t rank = 0; rank < results.size(); ++rank) {
    const double t = results.size() > 1 ? static_cast<double>(rank) / (results.size() - 1) : 0.0;
    for (int b = 0; b < kNumBoxes; ++b) {
      const Box& box = model.boxes()[b];
      visualization_msgs::Marker m;
      m.header.frame_id = frame_id;
      m.header.stamp = stamp;
      m.ns = "grasp_" + std::to_string(rank);
      m.id = b;
      m.type = visualization_msgs::Marker::CUBE;
      m.action = visualization_msgs::Marker::ADD;
      Eigen::Isometry3d pose = results[rank].pose * Eigen::Translation3d(box.centre().cast<double>());
      m.pose = tf2::toMsg(pose);
      m.scale.x = box.size().x();
      m.scale.y = box.size().y();
      m.scale.z = box.size().z();
      m.color.r = static_cast<float>(t);
      m.color.g = static_cast<float>(1.0 - t);
      m.color.b = 0.f;
      const bool inner = b == static_cast<int>(BoxId::kSpace) || b == static_cast<int>(BoxId::kTarget);
      m.color.a = (rank == 0 ? 0.8f : 0.35f) * (inner ? 0.4f : 1.0f);
      array.markers.push_back(m);
    }
  }
  return array;
}

sensor_msgs::PointCloud2 boxPointsCloud(const GraspEvaluator& evaluator, const PoseOffset& pose,
                                        const std::string& frame_id, const ros::Time& stamp) {
  pcl::PointCloud<pcl::PointXYZRGB> out;
  const auto& pts = evaluator.cloud().points();
  auto add = [&](BoxId id, uint8_t r, uint8_t g, uint8_t b) {
    for (int i : evaluator.pointsInBox(pose, id)) {
      pcl::PointXYZRGB p(r, g, b);
      p.x = pts[i].x();
      p.y = pts[i].y();
      p.z = pts[i].z();
      out.push_back(p);
    }
  };
  add(BoxId::kTarget, 0, 255, 0);
  add(BoxId::kPalm, 255, 0, 0);
  add(BoxId::kLeftFinger, 255, 0, 0);
  add(BoxId::kRightFinger, 255, 0, 0);
  add(BoxId::kSpace, 0, 200, 255);  // includes the target points again, drawn over them in cyan
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(out, msg);
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  return msg;
}

}  // namespace grasp_adjust
