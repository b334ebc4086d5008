/**
 * @file cloud_fusion.h
 * @brief Fusion of many clouds (head stereo, gripper stereo from several views) in an OctoMap occupancy tree, with
 * free-space clearing along each sensor ray so that moved or removed objects disappear (issue: multi-view fusion).
 */
#pragma once

#include <octomap/OcTree.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

#include <memory>
#include <string>
#include <vector>

namespace grasp_adjust {

/// Parameters of the fused map.
struct FusionParams {
  double resolution = 0.005;  ///< m, voxel edge (5 mm: finer than the grasp model's 7-20 mm clearances)
  Eigen::Vector3d workspace_min = Eigen::Vector3d(-1.0, -1.0, -0.5);  ///< m, map frame: nothing is kept outside
  Eigen::Vector3d workspace_max = Eigen::Vector3d(2.0, 1.0, 2.0);     ///< m
  double probability_hit = 0.7;   ///< OctoMap's sensor model: occupancy probability of an endpoint
  double probability_miss = 0.4;  ///< ... and of a cell a ray passes through
  /// Merge endpoints that fall in one voxel before casting rays (OctoMap's discretised insertion): one ray per voxel
  /// instead of one per point; a 640 x 480 cloud has tens of points per 5 mm voxel near the camera.
  bool merge_duplicates = true;
  /// Empty if usable, otherwise what is wrong.
  std::string validate() const;
};

/// What one insertion did.
struct InsertStats {
  size_t points_in = 0;       ///< finite points offered
  size_t points_used = 0;     ///< inside the workspace and within range
  size_t voxels_updated = 0;  ///< voxels whose occupancy this insertion updated (free and occupied)
};

class GripperModel;

/**
 * @brief What insert() takes from one sensor cloud: its finite points moved into the map frame by
 * @p map_from_sensor, the hand's own points (removeHandPoints: @p hand posed by @p hand_from_sensor, its boxes grown
 * by @p padding) left out first when @p hand is given, since they would stay in the map as obstacles.
 */
std::vector<Eigen::Vector3f> mapPoints(pcl::PointCloud<pcl::PointXYZ>& sensor_cloud,
                                       const Eigen::Isometry3f& map_from_sensor, const GripperModel* hand,
                                       const Eigen::Isometry3f& hand_from_sensor, float padding);

/**
 * @brief The occupancy map. Clouds are given in the map frame with the sensor origin they were seen from; points
 * beyond @p max_range clear the ray up to max_range but mark nothing (a far return says little at the gripper
 * camera's 30 mm baseline).
 *
 * insert() gives exactly the map of OctoMap's `insertPointCloud` (discretised when merge_duplicates is set): the same
 * rays (OctoMap's voxel walk), occupied endpoints winning over free cells, one update per voxel. It is our own
 * because it is measurably faster (bench/bench_fusion.cpp: several times OctoMap's on 640 x 480 clouds): the voxels
 * the rays touch are deduplicated in a dense byte grid over the rays' bounding box instead of OctoMap's hash sets,
 * and the tree's inner nodes are updated once per insertion instead of once per voxel.
 */
class CloudFusion {
 public:
  /// @throws std::invalid_argument for invalid parameters.
  explicit CloudFusion(const FusionParams& params = FusionParams());

  InsertStats insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin, double max_range);
  /// Centres of the occupied leaves inside the workspace (map frame).
  std::vector<Eigen::Vector3f> occupiedCentres() const;
  /// True if the voxel at @p point is known and occupied.
  bool occupied(const Eigen::Vector3f& point) const;
  /// True if the voxel at @p point is known and free.
  bool knownFree(const Eigen::Vector3f& point) const;
  /// Forgets everything.
  void reset();
  /// Marks every voxel in a box (map frame) free, e.g. where a tool knows an object was removed.
  void clearBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max);
  /// Writes the map as an OctoMap binary file (.bt); false with @p error on failure.
  bool save(const std::string& path, std::string& error) const;
  const octomap::OcTree& tree() const { return *tree_; }
  const FusionParams& params() const { return params_; }

 private:
  bool inWorkspace(const octomap::point3d& p) const;
  FusionParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  // Scratch of insert(), kept between calls so that insertions do not allocate: the dense mark grid, all zero
  // between insertions.
  std::vector<std::uint8_t> grid_;
};

}  // namespace grasp_adjust
