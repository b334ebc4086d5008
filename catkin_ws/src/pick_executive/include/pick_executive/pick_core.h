/**
 * @file pick_core.h
 * @brief ROS-free parts of the pick executive: the paper's fixed pregrasps, the grasp-to-pregrasp back-off along Gx,
 * pose validation, the pad-contact test and the hold verdict after the lift, and the phase names.
 *
 * Frames: every pose is of the gripper frame G (Gx approach, Gy between the fingertips, Gz = Gx x Gy) in a
 * gravity-aligned frame with z up (base_footprint in the simulator, identical to world there).
 */
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace pick_executive {

/// Phases of a pickup, numbered as the Pickup action's feedback constants.
enum class Phase : uint8_t {
  kMoveToPregrasp = 0,
  kSense = 1,
  kGlobalSearch = 2,
  kMoveToNewPregrasp = 3,
  kLocalSearch = 4,
  kGrasp = 5,
  kLift = 6,
  kVerdict = 7,
};

/// Upper-case name of @p phase as in Pickup.action ("MOVE_TO_PREGRASP", ...).
const char* phaseName(Phase phase);

/// Where the table and the workspace are, and how the hand is built (all m, in the gravity-aligned frame).
struct Workspace {
  double table_height = 0.75;        ///< z of the table top
  Eigen::Vector2d centre{0.6, 0.0};  ///< x, y of the workspace centre (the objects)
  Eigen::Vector2d robot{0.0, 0.0};   ///< x, y the side approach comes from (the robot's base)
  double fingertip_offset = 0.186;   ///< from G to the fingertip front along Gx (pr2_sim_bullet's URDF)
  double top_clearance = 0.18;       ///< fingertips above the table at the top pregrasp (paper)
  double side_clearance = 0.06;      ///< fingertips above the table at the side pregrasp (paper)
  double side_standoff = 0.15;       ///< fingertips this far before the centre at the side pregrasp (ours)

  /// Empty if usable, else what is wrong (non-finite values, robot at the centre, negative distances).
  std::string validate() const;
};

/// Pose of G at @p origin with axes Gx, Gy (normalised; @p gy must be orthogonal to @p gx) and Gz = Gx x Gy.
Eigen::Isometry3d poseFrom(const Eigen::Vector3d& origin, const Eigen::Vector3d& gx, const Eigen::Vector3d& gy);

/// The paper's top pregrasp: Gx straight down over the workspace centre, fingertips top_clearance above the table,
/// Gy horizontal and across the robot-to-centre direction (the fingers close across it, like a side grasp would).
Eigen::Isometry3d topPregrasp(const Workspace& ws);

/// The paper's side pregrasp: Gx horizontal from the robot towards the centre, Gz up, fingertips side_clearance
/// above the table and side_standoff before the centre.
Eigen::Isometry3d sidePregrasp(const Workspace& ws);

/// @p grasp moved by @p distance against its own Gx: the pregrasp of a grasp (distance > 0), or the grasp a
/// pregrasp looks at (distance < 0). Orientation unchanged.
Eigen::Isometry3d backOff(const Eigen::Isometry3d& grasp, double distance);

/// True if @p grasp approaches from above: Gx within 45 deg of straight down (a top grasp for the reactive grasp's
/// retry distance), false otherwise (side grasp).
bool isTopGrasp(const Eigen::Isometry3d& grasp);

/**
 * @brief Gripper views for multi-view sensing (issue 8): @p count poses of G looking at @p target, the pregrasp
 * swung about an axis through @p target by angles spread evenly over [-arc/2, arc/2] (rad).
 *
 * The axis swings the camera across the direction the head cannot see well: for a top pregrasp (isTopGrasp) the
 * horizontal axis across the robot-to-target direction, so the views look at the target's near and far sides; for
 * a side pregrasp the vertical, so they look at its left and right. The pregrasp's own view (angle 0, when
 * @p count is odd) comes last: the hand ends where the single-view pipeline would be. @p count < 2 or a zero arc
 * give the pregrasp alone.
 */
std::vector<Eigen::Isometry3d> viewArc(const Eigen::Isometry3d& pregrasp, const Eigen::Vector3d& target,
                                       const Eigen::Vector2d& robot, int count, double arc);

/// True if @p a is within @p position (m) and @p angle (rad) of @p b: a move with an object in the hand that ended
/// BLOCKED this close to its target did arrive; only the object's weight keeps the compliant arm from the
/// simulator's 2 mm / 0.02 rad reach tolerance (a 1 kg object sags a 1500 N/m arm by 7 mm).
bool closeTo(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double position, double angle);

/// Empty if the position is finite and the quaternion finite and within @p tolerance of unit norm, else why not.
std::string validatePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                         double tolerance = 1e-3);

/**
 * @brief True if any pad cell (PressureState cells 7-21, the 5 x 3 pad facing the other finger) of one fingertip
 * reads more than @p margin counts above its baseline.
 *
 * Only the pad counts: an object held between the fingers presses the pads, while the tip and side cells also fire
 * on a table or a neighbour. Cells missing from either array (wrong length) do not count.
 */
bool padTouched(const std::vector<int16_t>& baseline, const std::vector<int16_t>& reading, int margin);

/// Inputs of the hold verdict after the lift.
struct HoldEvidence {
  double gap = 0.0;         ///< m, finger gap now (sum of the finger joints)
  bool left_pad = false;    ///< left pad touched (padTouched)
  bool right_pad = false;   ///< right pad touched
  bool pads_known = false;  ///< pressure data were available for the pad test
};

/// Thresholds of the hold verdict.
struct HoldParams {
  double empty_gap = 0.0;         ///< m, gap of the closed, empty gripper
  double min_object_gap = 0.002;  ///< m above empty_gap that counts as something between the fingers
  bool require_pads = true;       ///< also require both pads to touch (false: opening only, for hands without pads)
};

/// Verdict of a hold: @c held, and if not, why (for the result message).
struct HoldVerdict {
  bool held = false;
  std::string reason;
};

/// Held when the fingers stopped short of closing (gap > empty_gap + min_object_gap) and, with require_pads, both
/// pads touch; missing pad data with require_pads is not held.
HoldVerdict judgeHold(const HoldEvidence& evidence, const HoldParams& params);

/// Per-cell maximum over @p samples (the baseline an untouched pad gives; the maximum keeps noise below the
/// margin). Samples of another length than the first are skipped; empty if there is none.
std::vector<int16_t> baselineOf(const std::vector<std::vector<int16_t>>& samples);

/// Where the @p n-th object (from 0) released into a bin centred at @p centre goes: the points of a 3 x 3 grid
/// @p spread apart, corners first, then the edges' middles, then the centre, again and again. Released over one
/// point, upright objects land standing on each other (pick_executive README, clear_table).
Eigen::Vector2d binReleasePoint(const Eigen::Vector2d& centre, double spread, int n);

}  // namespace pick_executive
