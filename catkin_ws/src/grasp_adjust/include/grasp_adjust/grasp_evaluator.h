/**
 * @file grasp_evaluator.h
 * @brief The paper's seven-feature grasp cost (section 5), with a brute-force and a fast evaluator.
 */
#pragma once

#include "grasp_adjust/cell_grid.h"
#include "grasp_adjust/gripper_model.h"
#include "grasp_adjust/prepared_cloud.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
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
  const Eigen::Vector3d& pivotG() const { return pivot_g_; }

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
  /// Cell (m) of the fast evaluator's per-yaw grids.
  double view_cell = 0.02;
  /// Per-yaw views kept (least recently used dropped first); a global search visits about 20 yaws.
  int max_views = 48;
  /// A yaw gets a view on its view_after-th evaluation; before that, evaluate() rotates only the points in the
  /// world box around the posed model. A local search uses most yaws a few times only, a global one many times.
  int view_after = 4;
};

/**
 * @brief Scores poses against a prepared cloud.
 *
 * A pose's rotation is R = Rz(yaw) R0, so for one yaw the boxes of the model, axis-aligned in frame G, are
 * axis-aligned in the rotated coordinates q = R^T p of the cloud, and the pose's translation only shifts them there
 * by c = R^T o. evaluate() therefore keeps, per yaw, a "view": q of every point, sorted into a grid, and scores a pose
 * by visiting only the grid rows under the model's bounding box. A global search visits few yaws (the start yaws
 * plus a few rotation steps) many times, so views are shared by all start poses; a yaw that has come only a few times
 * is evaluated directly from the points in the world box around the posed model (EvaluationParams::view_after).
 *
 * evaluateBruteForce() scans every point and is the reference. Both compute p_G = q - c with the same float
 * arithmetic and sum in fixed point (2^-20 m for the centroid, 2^-20 for the normals terms), which makes the sums
 * independent of the visiting order: the two give bit-identical features. The fixed point (truncation) changes the
 * centroid by under 1 um and each normals term by under 1e-6.
 */
class GraspEvaluator {
 public:
  GraspEvaluator(const GripperModel& model, PreparedCloud::Ptr cloud, const PoseFrame& frame,
                 const EvaluationParams& params);

  Features evaluate(const PoseOffset& s);
  /// Features of several poses, the same as evaluate() on each; poses sharing one yaw (the translation probes of a
  /// descent step) are scored from one gather of the cloud, which is faster.
  void evaluateSameYaw(const std::vector<PoseOffset>& poses, std::vector<Features>& out);
  Features evaluateBruteForce(const PoseOffset& s) const;
  double cost(const Features& f) const { return params_.weights.cost(f); }

  const GripperModel& model() const { return model_; }
  const PoseFrame& frame() const { return frame_; }
  const PreparedCloud& cloud() const { return *cloud_; }
  /// Number of evaluate() calls so far, and how many per-yaw views they built.
  size_t evaluations() const { return evaluations_; }
  size_t viewsBuilt() const { return views_built_; }
  /// Points visited by the last evaluate() (those under the model's bounding box, cell-rounded).
  size_t lastVisited() const { return last_visited_; }
  /// Points visited by all evaluate() calls so far.
  size_t totalVisited() const { return total_visited_; }

  /// Indices of the cloud points inside box @p id at state @p s (for debug clouds and tests).
  std::vector<int> pointsInBox(const PoseOffset& s, BoxId id) const;

 private:
  /// The cloud rotated into the axes of frame G at one yaw, sorted into a grid.
  struct View {
    double yaw = 0;
    float rt[9];                             // R^T, row-major
    std::array<std::vector<float>, 4> data;  // q x, q y, q z, normal component along Gy; in grid order
    CellGrid grid;
    size_t last_use = 0;
  };
  struct Accumulator;

  /// R^T of @p pose (world_from_gripper) as floats, and c = R^T o.
  void rotationOf(const Eigen::Isometry3d& pose, float (&rt)[9], float (&c)[3]) const;
  /// Fills ranges_ with the view's grid rows (slot ranges) under the model's boxes for every shift c in
  /// [cmin, cmax].
  void rowRanges(const View& v, const float (&cmin)[3], const float (&cmax)[3]);
  /// Copies the view's points of ranges_ into gather_; returns their number.
  size_t gatherRanges(const View& v);
  /// The view of @p yaw, built once the yaw has been asked for view_after times; nullptr before.
  View* viewToUse(double yaw, size_t poses);
  /// Builds (or rebuilds the least recently used) view for @p yaw.
  View& viewFor(double yaw);
  Features evaluateDirect(const PoseOffset& s, const Eigen::Isometry3d& pose, const float (&rt)[9],
                          const float (&c)[3]);
  void accumulate(size_t n, const float* qx, const float* qy, const float* qz, const float* ngy, const float (&c)[3],
                  Accumulator& acc) const;
  Features finish(const Accumulator& acc, const PoseOffset& s, const Eigen::Isometry3d& pose) const;

  GripperModel model_;
  PreparedCloud::Ptr cloud_;
  PoseFrame frame_;
  EvaluationParams params_;
  float boxes_[5][6];         // palm, fingers, space, target as (min x, max x, min y, max y, min z, max z)
  Box bounds_;                // model_.bounds()
  bool finger_rows_ = false;  // fingers and space share x and z limits: the kernel's shortcut
  std::vector<View> views_;
  std::array<std::vector<float>, 4> gather_;           // points under the model (evaluate) or being sorted (view build)
  std::vector<uint32_t> order_;                        // scratch of the view build
  std::vector<std::pair<uint32_t, uint32_t>> ranges_;  // scratch of evaluateSameYaw: view slots under the model
  std::unordered_map<double, size_t> yaw_uses_;        // evaluations per yaw without a view
  size_t evaluations_ = 0;
  size_t views_built_ = 0;
  size_t last_visited_ = 0;
  size_t total_visited_ = 0;
};

}  // namespace grasp_adjust
