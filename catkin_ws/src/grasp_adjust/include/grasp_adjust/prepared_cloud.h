/**
 * @file prepared_cloud.h
 * @brief Point cloud ready for grasp evaluation: world frame, normals, table removed, cropped, indexed.
 */
#pragma once

#include <pcl/octree/octree_search.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace grasp_adjust {

/// Parameters of cloud preparation; defaults documented in the package README and config/grasp_adjust.yaml.
struct PrepareParams {
  /// Voxel leaf (m) for downsampling before the search; 0 disables. Makes the point-count features independent
  /// of the distance to the camera and bounds the points near the hand (see README, "Speed").
  double voxel_size = 0.003;
  /// Points lower than table_height + table_margin (m) are table, not object.
  double table_margin = 0.005;
  /// Octree leaf (m) of the spatial index used by the fast evaluator.
  double index_resolution = 0.01;
  /// Organised clouds: normals on every normal_stride-th row and column only (the other points are dropped).
  /// Stride 2 quarters the normals time; at the gripper's range (pixel footprint about 0.8 mm at 0.25 m) the
  /// kept points are still denser than voxel_size, so the prepared cloud barely changes.
  int normal_stride = 2;
  /// Organised clouds: integral-image normals (PCL AVERAGE_3D_GRADIENT) with these settings.
  float normal_max_depth_change = 0.02f;
  float normal_smoothing_size = 10.0f;
  /// Unorganised clouds: OMP k-neighbour normals with this k and thread count (0 = all cores).
  int normal_k = 12;
  int normal_threads = 1;
};

/// Counts of each preparation stage, for diagnostics and error messages.
struct PrepareStats {
  size_t input_points = 0;
  size_t finite_points = 0;
  size_t above_table = 0;
  size_t in_region = 0;
  size_t output_points = 0;
};

/// Axis-aligned region of the world frame.
struct Region {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(-1e9f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(1e9f);
};

/**
 * @brief The cloud the evaluators read: world-frame points with unit normals (or NaN where none could be
 * estimated), no table points, inside the search region, optionally voxel-filtered, with an octree index.
 * Immutable once built, so one instance may be shared by several searches.
 */
class PreparedCloud {
 public:
  using Ptr = std::shared_ptr<const PreparedCloud>;

  /// Builds from world-frame points with normals (non-finite points are dropped).
  PreparedCloud(const pcl::PointCloud<pcl::PointNormal>& world_cloud, const PrepareParams& params, bool has_table,
                double table_height, const Region& region);

  size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  bool hasTable() const { return has_table_; }
  double tableHeight() const { return table_height_; }
  const PrepareStats& stats() const { return stats_; }

  /// Indices (ascending) of the points inside the world-frame box [min, max].
  void boxSearch(const Eigen::Vector3f& min, const Eigen::Vector3f& max, std::vector<int>& indices) const;

 private:
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> normals_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz_;
  std::unique_ptr<pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>> octree_;
  bool has_table_;
  double table_height_;
  PrepareStats stats_;
};

/**
 * @brief Normals for a cloud in its sensor frame, oriented towards @p viewpoint (the sensor origin).
 *
 * Organised clouds (height > 1) use PCL's integral-image estimation, others PCL's OMP k-neighbour estimation.
 * The output has one point per input point (organised input: per kept point of the stride, still organised);
 * normals are NaN where none could be estimated.
 */
pcl::PointCloud<pcl::PointNormal>::Ptr computeNormals(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                      const PrepareParams& params,
                                                      const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero());

/**
 * @brief The whole preparation of a sensor cloud: normals in the sensor frame (oriented towards its origin), then
 * the transform to the world frame, table removal, cropping to @p region, voxel filter and index.
 */
PreparedCloud::Ptr prepareCloud(const pcl::PointCloud<pcl::PointXYZ>& sensor_cloud,
                                const Eigen::Isometry3f& world_from_sensor, const PrepareParams& params, bool has_table,
                                double table_height, const Region& region);

}  // namespace grasp_adjust
