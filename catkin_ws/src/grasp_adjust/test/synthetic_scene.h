/**
 * @file synthetic_scene.h
 * @brief Deterministic tabletop clouds for tests and benchmarks: boxes and cylinders on a table, ray cast from a
 * pinhole camera into an organised cloud in the camera's optical frame.
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <vector>

namespace grasp_adjust {
namespace testing {

struct Shape {
  enum Type { kBox, kCylinder } type = kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_from_shape; shape centred at its origin
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);  ///< box: full extents; cylinder: (2r, 2r, height)
};

struct Scene {
  std::vector<Shape> shapes;
  double table_height = 0.0;  ///< table is the plane z = table_height (infinite)
  bool has_table = true;
};

/// Box of extents @p size standing on the table at (x, y), rotated @p yaw about z.
Shape boxOnTable(double x, double y, double yaw, const Eigen::Vector3d& size, double table_height = 0.0);
/// Upright cylinder of diameter @p d and height @p h standing on the table at (x, y).
Shape cylinderOnTable(double x, double y, double d, double h, double table_height = 0.0);

/// World-from-optical pose of a camera at @p eye looking at @p target (optical z forward, x right, y down).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitX());

/// Ray casts the scene: organised width x height cloud in the optical frame, NaN where no surface was hit or
/// beyond @p max_range. @p noise_sigma (m) adds seeded Gaussian depth noise.
pcl::PointCloud<pcl::PointXYZ> renderCloud(const Scene& scene, const Eigen::Isometry3d& world_from_optical, int width,
                                           int height, double focal_px, double max_range = 1.5,
                                           double noise_sigma = 0.0, unsigned seed = 1);

/// Top grasp: Gx straight down, Gy at @p yaw in the table plane, the point @p pivot_g of frame G at @p pivot.
Eigen::Isometry3d topGrasp(const Eigen::Vector3d& pivot, double yaw,
                           const Eigen::Vector3d& pivot_g = Eigen::Vector3d(0.16, 0, 0));
/// Side grasp: Gx horizontal at @p heading, Gz up, Gy horizontal across; @p pivot_g of frame G at @p pivot.
Eigen::Isometry3d sideGrasp(const Eigen::Vector3d& pivot, double heading,
                            const Eigen::Vector3d& pivot_g = Eigen::Vector3d(0.16, 0, 0));

/// The benchmark scene of the issue: table plus five boxes and cylinders, seen from 0.25 m above.
Scene clutteredTabletop();

}  // namespace testing
}  // namespace grasp_adjust
