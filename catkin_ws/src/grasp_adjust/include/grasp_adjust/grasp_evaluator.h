/**
 * @file grasp_evaluator.h
 * @brief The paper's seven-feature grasp cost (section 5), with a brute-force and a fast evaluator.
 */
#pragma once

#include "grasp_adjust/gripper_model.h"
#include "grasp_adjust/prepared_cloud.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <vector>

namespace grasp_adjust {

/// Feature indices, in the paper's order.
enum Feature {
  kPointCost = 0,
  kNormals,
  kSymmetry,
  kCentroidError,
  kCollisionCount,
  kTranslationCost,
  kRotationCost,
  kNumFeatures
};

/// Feature values of one pose plus the counts behind them.
struct Features {
  std::array<double, kNumFeatures> value{};  ///< raw feature values, see GraspFeatures.msg for units
  unsigned target_points = 0;
  unsigned space_points = 0;
  unsigned collision_points = 0;  ///< cloud points in palm or fingers
  double table_penetration = 0;   ///< m below the table of the lowest palm/finger corner
  double opening = 0;             ///< m, suggested finger gap
  bool touchesCloud() const { return target_points + space_points + collision_points > 0; }
};

/// Weights of the cost; defaults are the paper's [-0.01, -0.3, -0.1, 10, 1, 1, 1].
struct FeatureWeights {
  std::array<double, kNumFeatures> w{{-0.01, -0.3, -0.1, 10.0, 1.0, 1.0, 1.0}};
  double cost(const Features& f) const {
    double c = 0;
    for (int i = 0; i < kNumFeatures; ++i) c += w[i] * f.value[i];
    return c;
  }
};

/// Search state: offset of the grasp point from its intended position (world frame, m) and the rotation about
/// world vertical through it (rad). The grasp point ("pivot") is the target box centre.
struct PoseOffset {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double yaw = 0;
};

/// Converts search states to gripper poses around an intended pose.
class PoseFrame {
 public:
  /// @param intended world_from_gripper at the intended grasp; @param pivot_g the rotation pivot in frame G.
  PoseFrame(const Eigen::Isometry3d& intended, const Eigen::Vector3d& pivot_g);
  /// world_from_gripper of a state: R = Rz(yaw) * R0, pivot moved by the translation.
  Eigen::Isometry3d pose(const PoseOffset& s) const;
  const Eigen::Isometry3d& intended() const { return intended_; }
  const Eigen::Vector3d& pivotWorld() const { return pivot_w_; }

 private:
  Eigen::Isometry3d intended_;
  Eigen::Vector3d pivot_g_;
  Eigen::Vector3d pivot_w_;
};

/// Evaluation settings that are not feature weights.
struct EvaluationParams {
  FeatureWeights weights;
  /// Collision points added per mm that a palm or finger box reaches below the table: a graded penalty so that
  /// descent lifts the hand (a fixed count would give no direction).
  double table_penalty_per_mm = 10.0;
  /// Margin (m) on each side of the object width seen in the space box when suggesting the opening.
  double opening_margin = 0.01;
  /// The fast evaluator caches the points around a pose and reuses them for poses within this translation (m)
  /// and yaw (rad) of it. The default translation covers the +-2 step probes of one descent step (t = 0.002 m);
  /// a yaw of 0 rebuilds on every rotation probe, which measured faster than a cache wide enough for them, since
  /// a rotation sweeps the far end of the model by 0.144 m per radian.
  double cache_translation = 0.008;
  double cache_yaw = 0.0;
};

/**
 * @brief Scores poses against a prepared cloud.
 *
 * evaluate() tests only the points near the posed model: it queries the cloud's octree once for a neighbourhood
 * that holds every box of every pose within EvaluationParams::cache_translation / cache_yaw, then reuses it.
 * evaluateBruteForce() scans every point and is the reference: both give bit-identical features, because they run
 * the same per-point code on the same points in the same order.
 */
class GraspEvaluator {
 public:
  GraspEvaluator(const GripperModel& model, PreparedCloud::Ptr cloud, const PoseFrame& frame,
                 const EvaluationParams& params);

  Features evaluate(const PoseOffset& s);
  Features evaluateBruteForce(const PoseOffset& s) const;
  double cost(const Features& f) const { return params_.weights.cost(f); }

  const GripperModel& model() const { return model_; }
  const PoseFrame& frame() const { return frame_; }
  const PreparedCloud& cloud() const { return *cloud_; }
  /// Number of evaluate() calls so far, and how many rebuilt the neighbourhood cache.
  size_t evaluations() const { return evaluations_; }
  size_t cacheRebuilds() const { return rebuilds_; }

  /// Indices of the cloud points inside box @p id at state @p s (for debug clouds and tests).
  std::vector<int> pointsInBox(const PoseOffset& s, BoxId id) const;

 private:
  struct Accumulator;
  void rebuildCache(const PoseOffset& s);
  Features finish(const Accumulator& acc, const PoseOffset& s, const Eigen::Isometry3d& pose) const;

  GripperModel model_;
  PreparedCloud::Ptr cloud_;
  PoseFrame frame_;
  EvaluationParams params_;
  float cache_margin_ = 0;
  bool cache_valid_ = false;
  PoseOffset cache_centre_;
  std::vector<Eigen::Vector3f> cache_points_;
  std::vector<Eigen::Vector3f> cache_normals_;
  std::vector<int> scratch_;
  size_t evaluations_ = 0;
  size_t rebuilds_ = 0;
};

}  // namespace grasp_adjust
