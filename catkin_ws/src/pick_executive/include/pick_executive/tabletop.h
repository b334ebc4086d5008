/**
 * @file tabletop.h
 * @brief Objects on the table from a (head) cloud, and top pregrasps aimed at them instead of the paper's fixed one
 * (ROS-free, PCL).
 */
#pragma once

#include "pick_executive/pick_core.h"

#include <grasp_adjust/gripper_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace pick_executive {

/// One object (cluster of points) standing on the table, in the gravity-aligned frame.
struct TabletopCluster {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< axis-aligned bounds
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  /// The minimum-area rectangle, seen from above, around the points of the top band (TabletopParams::top_band): the
  /// direction of its shorter side (unit; the fingers close along it), and its sides' lengths.
  Eigen::Vector2d minor_axis{0.0, 1.0};
  double width = 0.0;   ///< m, the rectangle's side along minor_axis
  double length = 0.0;  ///< m, its side across minor_axis
  /// Area of those points' convex hull over the rectangle's: 1 for a box seen whole, pi/4 for a standing cylinder.
  double fill = 1.0;
  size_t points = 0;  ///< after the voxel filter
};

/// Segmentation parameters (ours; the paper used fixed pregrasps).
struct TabletopParams {
  double min_height = 0.01;               ///< m above the table: lower points are the table (stereo noise is ~2 mm)
  double max_height = 0.40;               ///< m above the table: higher points are not objects (the hand, the robot)
  Eigen::Vector2d half_size{0.35, 0.35};  ///< half extent of the region searched around Workspace::centre
  double voxel = 0.005;                   ///< m, voxel grid before clustering
  double tolerance = 0.015;               ///< m, Euclidean cluster tolerance (objects closer than this merge)
  int min_points = 20;                    ///< after the voxel filter: fewer is noise
  /// Clusters with fewer points (after the voxel filter) come after all the others: the sliver of an object that the
  /// head sees past another one (6-14 mm wide, 20-41 points in the paper clutter runs of 2026-12-18), aimed at first,
  /// led the hand into the object hiding it (14 of 30 failed pickups in two runs); once the others are gone it is seen
  /// whole. The smallest paper object seen whole (a 5 x 15 cm eraser) holds about 300. 0: nearest first only.
  int well_seen_points = 60;
  /// m: the outline (TabletopCluster::minor_axis, width, length, fill) is of the points this far below the cluster's
  /// top, the part of the highest object a grasp from above meets first: of two merged objects, the one standing
  /// out (a lying spam can 6 cm high against a 4 cm foam ball); above the 2-3 mm of the head stereo's noise.
  double top_band = 0.015;
  /// Empty if usable, else what is wrong.
  std::string validate() const;
};

/**
 * @brief Clusters of the points of @p cloud (gravity-aligned frame) between min_height and max_height above the
 * table, inside the region around the workspace centre, sorted by horizontal distance to the centre (nearest
 * first), those with fewer than TabletopParams::well_seen_points after all the others. Non-finite points are
 * skipped.
 */
std::vector<TabletopCluster> segmentTabletop(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Workspace& ws,
                                             const TabletopParams& params);

/**
 * @brief Index in @p clusters of the one a pregrasp aimed at @p aim (horizontal, gravity-aligned frame) means: the
 * nearest to it, by the horizontal distance from @p aim to the cluster's bounds (0 when they span it), ties within
 * 1 mm going to the nearer centroid; -1 if none lies within @p max_offset.
 */
int aimedCluster(const std::vector<TabletopCluster>& clusters, const Eigen::Vector2d& aim, double max_offset);

/**
 * @brief A top pregrasp aimed at @p cluster: Gx straight down over its centroid, Gy along its minor axis (the fingers
 * close across its narrow side; of the two signs, the one nearer the fixed top pregrasp's Gy), and the fingertips
 * @p backoff above the grasp, whose fingertips reach @p depth below the cluster's top but stay @p min_above_table
 * above the table. So low objects get a grasp at their own height, not the fixed pregrasp's 8 cm.
 */
Eigen::Isometry3d pregraspAbove(const TabletopCluster& cluster, const Workspace& ws, double backoff,
                                double depth = 0.03, double min_above_table = 0.015);

/**
 * @brief Points of @p cloud (gravity-aligned frame) in the way of a hand coming straight down to the top pregrasp
 * @p pregrasp: inside one of the boxes @p hand (frame G: palm and fingers) grown by @p margin, or anywhere above one
 * (towards -Gx, where the hand comes from at carry height). Non-finite points are skipped.
 */
size_t pointsInDescent(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Isometry3d& pregrasp,
                       const std::vector<grasp_adjust::Box>& hand, double margin);

/// A top pregrasp chosen for a clear way down (clearPregraspAbove).
struct ClearPregrasp {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double turn = 0;            ///< rad about the vertical from pregraspAbove's (fingers across the minor axis)
  size_t blocking = 0;        ///< pointsInDescent of the chosen pose
  size_t blocking_first = 0;  ///< pointsInDescent of pregraspAbove's own pose
};

/**
 * @brief pregraspAbove(), turned about the vertical when a neighbour stands in the hand's way down (ours: the
 * fixed and the plain AUTO pregrasps came down on taller neighbours, a MOTION_BLOCKED at every try). Tries the
 * turns 0, 90, 45 and -45 deg in that order, each only if the cluster's extent across the fingers (bounded by
 * |cos| width + |sin| length) leaves @p margin on each side within @p max_opening (turn 0 always), and takes the
 * first with at most @p max_points points of @p obstacles in its way (pointsInDescent with @p hand and @p margin),
 * else the one with the fewest.
 */
ClearPregrasp clearPregraspAbove(const TabletopCluster& cluster, const pcl::PointCloud<pcl::PointXYZ>& obstacles,
                                 const Workspace& ws, double backoff, double depth,
                                 const std::vector<grasp_adjust::Box>& hand, double margin, double max_opening,
                                 size_t max_points);

/**
 * @brief True if the head's outline of @p cluster asks for a squeeze across its narrow side (squeezeYawWindow about
 * TabletopCluster::minor_axis): it is at least @p min_elongation times longer than wide, or a box (its outline fills
 * at least @p min_fill of its rectangle), and no wider than @p max_width (wider: merged objects, or one the fingers
 * cannot span whole, whose narrow axis says nothing of the part a grasp can hold).
 */
bool squeezeAcross(const TabletopCluster& cluster, double min_elongation, double min_fill, double max_width);

/**
 * @brief The yaw offsets [first, second] (rad, about the world vertical; AdjustGrasp.action's min_yaw and max_yaw)
 * that keep the closing direction Gy of @p grasp within @p max_angle (rad, in [0, pi/2)) of the horizontal line
 * @p axis, either way along it (the gripper is symmetric). Ours: an elongated object squeezed far off its narrow
 * axis meets the pads with two corners and slides out along them, out of the 23 mm pads (the eraser of a generated
 * pile, squeezed 56 deg off, went 4 cm out of the fingers).
 */
std::pair<double, double> squeezeYawWindow(const Eigen::Isometry3d& grasp, const Eigen::Vector3d& axis,
                                           double max_angle);

/**
 * @brief The yaw offsets [first, second] (rad, about the world vertical; AdjustGrasp.action's min_yaw and max_yaw)
 * that keep the heading of @p grasp's approach Gx within @p max_turn (rad, (0, pi]) of @p heading (rad): a side
 * pickup's bound on its searches' total turn (pick_executive's ~side_max_turn). Clamped to [-pi, pi], and all of
 * it for a max_turn of pi or more.
 */
std::pair<double, double> turnYawWindow(const Eigen::Isometry3d& grasp, double heading, double max_turn);

}  // namespace pick_executive
