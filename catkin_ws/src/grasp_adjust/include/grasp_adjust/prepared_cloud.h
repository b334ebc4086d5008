/**
 * @file prepared_cloud.h
 * @brief Point cloud ready for grasp evaluation: world frame, normals, table removed, cropped, indexed.
 */
#pragma once

#include "grasp_adjust/cell_grid.h"
#include "grasp_adjust/gripper_model.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>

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
  /// Isolated points (stereo mismatches, speckles at long range) are dropped after the voxel filter: a point with
  /// fewer than outlier_min_neighbours others within outlier_radius (m) goes (PCL RadiusOutlierRemoval). A surface
  /// voxelised at 3 mm has about 30 neighbours in 1 cm, an edge about 10. 0 disables (the core's default; the
  /// nodelet's config enables it), so that a view of an empty table is EMPTY_CLOUD, not NO_VIABLE_GRASP.
  int outlier_min_neighbours = 0;
  double outlier_radius = 0.01;
  /// Cell (m) of the uniform grid index used by the fast evaluator.
  double index_resolution = 0.01;
  /// Organised clouds: normals on every s-th row and column only (the other points are dropped), s the largest
  /// stride up to max_normal_stride that keeps neighbouring samples no farther apart than voxel_size (measured on
  /// the cloud). The voxel filter would merge the dropped points anyway; stride 3 cuts the normals time from
  /// 48 ms to 5 ms on the 640 x 480 benchmark cloud. 1 disables.
  int max_normal_stride = 4;
  /// Organised clouds: normals only on the image rectangle holding the (strided) points inside the search region,
  /// grown by the smoothing window and two samples, where they equal the whole image's (a local search's region
  /// covers a fraction of the gripper camera's image). false: the whole image, the reference of the tests.
  bool crop_image = true;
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
  size_t outliers = 0;  ///< isolated points removed (after the voxel filter)
  size_t output_points = 0;
};

/// Axis-aligned region of the world frame.
struct Region {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(-1e9f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(1e9f);
};

/**
 * @brief The cloud the evaluators read: world-frame points with unit normals (or NaN where none could be
 * estimated), no table points, inside the search region, optionally voxel-filtered, with a grid index.
 * Points are stored cell by cell (so a box query is a few contiguous ranges), both as Eigen vectors and as
 * float arrays for the evaluators' vectorised loop. Immutable once built, so one instance may be shared by
 * several searches.
 *
 * The index is our own flat grid rather than PCL's octree: on the benchmark cloud the octree's boxSearch cost more
 * than the evaluation it served (see README, "Speed").
 */
class PreparedCloud {
 public:
  friend std::shared_ptr<const PreparedCloud> prepareCloud(const pcl::PointCloud<pcl::PointXYZ>&,
                                                           const Eigen::Isometry3f&, const PrepareParams&, bool, double,
                                                           const Region&);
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

  /// Structure-of-arrays copy: x, y, z, normal x, normal y, normal z.
  const float* x() const { return soa_[0].data(); }
  const float* y() const { return soa_[1].data(); }
  const float* z() const { return soa_[2].data(); }
  const float* nx() const { return soa_[3].data(); }
  const float* ny() const { return soa_[4].data(); }
  const float* nz() const { return soa_[5].data(); }

  /// Calls @p fn(begin, end) for the index range of every grid cell meeting the world box [min, max], in ascending
  /// index order. The ranges may hold points outside the box (cells are larger than the query's rim).
  template <class Fn>
  void forEachCellRange(const Eigen::Vector3f& min, const Eigen::Vector3f& max, Fn&& fn) const {
    if (grid_.empty()) return;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      // Outside the grid on an axis: nothing there.
      if (max[a] < grid_.origin[a] || min[a] > grid_.origin[a] + grid_.dims[a] * grid_.cell) return;
      lo[a] = grid_.cellOf(min[a], a);
      hi[a] = grid_.cellOf(max[a], a);
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        // Cells of one row are contiguous in storage: one range per row.
        const uint32_t begin = grid_.offset(lo[0], j, k), end = grid_.endOffset(hi[0], j, k);
        if (begin < end) fn(begin, end);
      }
    }
  }

 private:
  void buildIndex(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& normals,
                  double resolution);

  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> normals_;
  std::array<std::vector<float>, 6> soa_;
  CellGrid grid_;
  bool has_table_;
  double table_height_;
  PrepareStats stats_;
};

/// Median distance between horizontally adjacent valid points of an organised cloud (0 if none), sampled on about
/// 32 rows: the spacing a stride multiplies.
float sampleSpacing(const pcl::PointCloud<pcl::PointXYZ>& organised);

/**
 * @brief Normals for a cloud in its sensor frame, oriented towards @p viewpoint (the sensor origin).
 *
 * Organised clouds (height > 1) use PCL's integral-image estimation, others PCL's OMP k-neighbour estimation.
 * The output has one point per input point (organised input: per kept point of the stride, still organised);
 * normals are NaN where none could be estimated.
 */
pcl::PointCloud<pcl::PointNormal>::Ptr computeNormals(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                      const PrepareParams& params,
                                                      const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero(),
                                                      int stride = 0);

/// The row and column stride of an organised cloud's normals (PrepareParams::max_normal_stride); 1 for others.
/// computeNormals() chooses it when given stride 0.
int normalStride(const pcl::PointCloud<pcl::PointXYZ>& cloud, const PrepareParams& params);

/**
 * @brief The whole preparation of a sensor cloud: normals in the sensor frame (oriented towards its origin), then
 * the transform to the world frame, table removal, cropping to @p region, voxel filter and index.
 */
PreparedCloud::Ptr prepareCloud(const pcl::PointCloud<pcl::PointXYZ>& sensor_cloud,
                                const Eigen::Isometry3f& world_from_sensor, const PrepareParams& params, bool has_table,
                                double table_height, const Region& region);

/**
 * @brief Sets to NaN the points of @p cloud (sensor frame) inside the hand's own palm and finger boxes grown by
 * @p padding, and those whose line of sight from the sensor crosses the palm or a finger (GripperModel::sightBox,
 * unpadded), with the hand at @p gripper_from_sensor. Returns how many it removed.
 *
 * The gripper camera sees its own open fingers (tens of thousands of points 18 cm above the table at the top
 * pregrasp); left in, every candidate near them counts them as collisions and an empty view looks cluttered. Nothing
 * can be seen through the hand, so points behind it are false stereo matches (the fingertips lie nearer than the
 * disparity range reaches). The model's finger boxes are at full opening, as the hand is when it looks. A box
 * holding the sensor hides nothing. NaN keeps an organised cloud organised.
 */
size_t removeHandPoints(pcl::PointCloud<pcl::PointXYZ>& cloud, const GripperModel& model,
                        const Eigen::Isometry3f& gripper_from_sensor, float padding);

}  // namespace grasp_adjust
