#include "pick_executive/tabletop.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace pick_executive {

std::string TabletopParams::validate() const {
  if (!std::isfinite(min_height) || !std::isfinite(max_height) || !(max_height > min_height))
    return "tabletop: max_height must be above min_height";
  if (!half_size.allFinite() || !(half_size.minCoeff() > 0)) return "tabletop: half_size must be positive";
  if (!(voxel > 0) || !(tolerance > voxel * 0.5) || !std::isfinite(tolerance))
    return "tabletop: voxel > 0 and tolerance > voxel / 2 required";
  if (min_points < 1) return "tabletop: min_points must be >= 1";
  if (well_seen_points < 0) return "tabletop: well_seen_points must be >= 0";
  if (!(top_band > 0) || !std::isfinite(top_band)) return "tabletop: top_band must be positive";
  return {};
}

std::vector<TabletopCluster> segmentTabletop(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Workspace& ws,
                                             const TabletopParams& params) {
  auto region = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  region->reserve(cloud.size() / 4);
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const double h = p.z - ws.table_height;
    if (h < params.min_height || h > params.max_height) continue;
    if (std::abs(p.x - ws.centre.x()) > params.half_size.x() || std::abs(p.y - ws.centre.y()) > params.half_size.y())
      continue;
    region->push_back(p);
  }
  std::vector<TabletopCluster> out;
  if (region->empty()) return out;
  auto filtered = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(region);
  grid.setLeafSize(params.voxel, params.voxel, params.voxel);
  grid.filter(*filtered);
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(filtered);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(params.tolerance);
  ec.setMinClusterSize(params.min_points);
  ec.setMaxClusterSize(static_cast<int>(filtered->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(filtered);
  ec.extract(clusters);
  for (const auto& idx : clusters) {
    TabletopCluster c;
    c.points = idx.indices.size();
    c.min = Eigen::Vector3d::Constant(1e9);
    c.max = Eigen::Vector3d::Constant(-1e9);
    for (int i : idx.indices) {
      const Eigen::Vector3d p = filtered->points[i].getVector3fMap().cast<double>();
      c.centroid += p;
      c.min = c.min.cwiseMin(p);
      c.max = c.max.cwiseMax(p);
    }
    c.centroid /= static_cast<double>(c.points);
    // Horizontal outline: the minimum-area rectangle, seen from above (OpenCV's rotating calipers), of the cluster's
    // top band. Its sides lie along a box's faces, which the fingers must close across (a grasp across a corner
    // pushes the box away); the principal axes of a near-square box's points follow where the head saw its sides
    // instead (a lying 10 x 8.5 cm spam can came out 45 deg off, 11 x 13 cm, in the pile runs of 2026-12-18). The
    // top band is the highest object of a cluster that merged two (a spam can touching a lower foam ball).
    std::vector<cv::Point2f> xy;
    xy.reserve(idx.indices.size());
    for (int i : idx.indices) {
      const pcl::PointXYZ& p = filtered->points[i];
      if (p.z >= c.max.z() - params.top_band) xy.emplace_back(p.x, p.y);
    }
    // A band of a few points is a spike of stereo noise above the object, not its top: the whole cluster instead.
    if (xy.size() < static_cast<size_t>(params.min_points)) {
      xy.clear();
      for (int i : idx.indices) xy.emplace_back(filtered->points[i].x, filtered->points[i].y);
    }
    const cv::RotatedRect rect = cv::minAreaRect(xy);
    const double angle = rect.angle * M_PI / 180.0;  // of the side whose length is rect.size.width
    const Eigen::Vector2d side(std::cos(angle), std::sin(angle));
    const bool width_first = rect.size.width <= rect.size.height;
    c.minor_axis = width_first ? side : Eigen::Vector2d(-side.y(), side.x());
    c.width = std::min(rect.size.width, rect.size.height);
    c.length = std::max(rect.size.width, rect.size.height);
    std::vector<cv::Point2f> hull;
    cv::convexHull(xy, hull);
    const double rect_area = static_cast<double>(rect.size.area());
    c.fill = rect_area > 0 ? std::min(1.0, cv::contourArea(hull) / rect_area) : 1.0;
    out.push_back(c);
  }
  const size_t well_seen = static_cast<size_t>(std::max(0, params.well_seen_points));
  std::sort(out.begin(), out.end(), [&](const TabletopCluster& a, const TabletopCluster& b) {
    const bool a_sliver = a.points < well_seen, b_sliver = b.points < well_seen;
    if (a_sliver != b_sliver) return b_sliver;
    return (a.centroid.head<2>() - ws.centre).norm() < (b.centroid.head<2>() - ws.centre).norm();
  });
  return out;
}

Eigen::Isometry3d pregraspAbove(const TabletopCluster& cluster, const Workspace& ws, double backoff, double depth,
                                double min_above_table) {
  const Eigen::Vector3d gx(0, 0, -1);
  Eigen::Vector3d gy(cluster.minor_axis.x(), cluster.minor_axis.y(), 0.0);
  const Eigen::Vector3d reference = topPregrasp(ws).linear().col(1);
  if (gy.dot(reference) < 0) gy = -gy;  // the gripper is symmetric: turn the wrist the short way
  const double tips_z = std::max(cluster.max.z() - depth, ws.table_height + min_above_table);
  const Eigen::Vector3d grasp_tips(cluster.centroid.x(), cluster.centroid.y(), tips_z);
  return backOff(poseFrom(grasp_tips - ws.fingertip_offset * gx, gx, gy), backoff);
}

size_t pointsInDescent(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Isometry3d& pregrasp,
                       const std::vector<grasp_adjust::Box>& hand, double margin) {
  const Eigen::Isometry3f g_from_world = pregrasp.inverse().cast<float>();
  const float m = static_cast<float>(margin);
  size_t n = 0;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector3f g = g_from_world * p.getVector3fMap();
    for (const grasp_adjust::Box& b : hand) {
      // Above the box bottom (Gx points down) and within its outline across the descent, grown by the margin.
      if (g.x() <= b.max.x() + m && g.y() >= b.min.y() - m && g.y() <= b.max.y() + m && g.z() >= b.min.z() - m &&
          g.z() <= b.max.z() + m) {
        ++n;
        break;
      }
    }
  }
  return n;
}

ClearPregrasp clearPregraspAbove(const TabletopCluster& cluster, const pcl::PointCloud<pcl::PointXYZ>& obstacles,
                                 const Workspace& ws, double backoff, double depth,
                                 const std::vector<grasp_adjust::Box>& hand, double margin, double max_opening,
                                 size_t max_points) {
  const Eigen::Isometry3d first = pregraspAbove(cluster, ws, backoff, depth);
  ClearPregrasp best;
  bool have = false;
  for (const double turn : {0.0, M_PI / 2, M_PI / 4, -M_PI / 4}) {
    const double across = std::abs(std::cos(turn)) * cluster.width + std::abs(std::sin(turn)) * cluster.length;
    if (turn != 0.0 && across + 2 * margin > max_opening) continue;
    // Gx is vertical, so turning about the vertical through the pregrasp's origin keeps the fingertips' point.
    Eigen::Isometry3d pose = first;
    pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * first.linear();
    const size_t blocking = pointsInDescent(obstacles, pose, hand, margin);
    if (turn == 0.0) best.blocking_first = blocking;
    if (!have || blocking < best.blocking) {
      best.pose = pose;
      best.turn = turn;
      best.blocking = blocking;
      have = true;
    }
    if (blocking <= max_points) break;
  }
  return best;
}

bool squeezeAcross(const TabletopCluster& cluster, double min_elongation, double min_fill, double max_width) {
  return (cluster.length >= min_elongation * cluster.width || cluster.fill >= min_fill) && cluster.width <= max_width;
}

std::pair<double, double> squeezeYawWindow(const Eigen::Isometry3d& grasp, const Eigen::Vector3d& axis,
                                           double max_angle) {
  const Eigen::Vector3d gy = grasp.linear().col(1);
  // Signed angle from the line to Gy about the vertical, folded into [-pi/2, pi/2]: Gy and -Gy close alike.
  const double d =
      std::remainder(std::atan2(axis.x() * gy.y() - axis.y() * gy.x(), axis.x() * gy.x() + axis.y() * gy.y()), M_PI);
  // A search's yaw turns Gy by itself (R = Rz(yaw) R0): the angle becomes d + yaw.
  return {-max_angle - d, max_angle - d};
}

std::pair<double, double> turnYawWindow(const Eigen::Isometry3d& grasp, double heading, double max_turn) {
  if (max_turn >= M_PI) return {-M_PI, M_PI};  // every heading is within pi of any other
  const Eigen::Vector3d gx = grasp.linear().col(0);
  // A yaw offset psi gives the grasp the heading atan2(gx) + psi; the window keeps that within max_turn of heading.
  const double turned = std::remainder(std::atan2(gx.y(), gx.x()) - heading, 2 * M_PI);
  return {std::max(-M_PI, -max_turn - turned), std::min(M_PI, max_turn - turned)};
}

int aimedCluster(const std::vector<TabletopCluster>& clusters, const Eigen::Vector2d& aim, double max_offset) {
  int best = -1;
  double best_gap = 0, best_centre = 0;
  for (size_t i = 0; i < clusters.size(); ++i) {
    const TabletopCluster& c = clusters[i];
    const Eigen::Vector2d nearest = aim.cwiseMax(c.min.head<2>()).cwiseMin(c.max.head<2>());
    const double gap = (nearest - aim).norm();
    const double centre = (c.centroid.head<2>() - aim).norm();
    if (gap > max_offset) continue;
    if (best < 0 || gap < best_gap - 1e-3 || (gap < best_gap + 1e-3 && centre < best_centre)) {
      best = static_cast<int>(i);
      best_gap = gap;
      best_centre = centre;
    }
  }
  return best;
}

}  // namespace pick_executive
