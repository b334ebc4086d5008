/**
 * @file reactive_grasp.h
 * @brief The contact-reactive grasp of Hsiao et al. 2010 (design notes section 4) as a ROS-free state machine:
 * guarded approach with back-off and side steps, compliant close, grasp adjustment from the pad contacts, firm
 * close, and a truthful verdict. Motion and pressure data come through the abstract HandMotion and TouchSource,
 * which the ROS layer implements with actionlib clients and a pressure subscriber, and the tests with a scripted
 * fake world.
 *
 * Gripper frame G (PR2, design notes section 2): x towards the fingertips (the approach), the fingers close along
 * y (left finger at +y), z by the right-hand rule (the pad column direction). The fingertip link frames are
 * parallel to G, so the right pad's column 0 lies on the -Gz side and the left pad's on the +Gz side.
 */
#pragma once

#include "reactive_tactile/contact_detector.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace reactive_tactile {

// ---------------------------------------------------------------------------------------------------------------
// Motion interface
// ---------------------------------------------------------------------------------------------------------------

/// Outcome of a hand motion: the values of MoveGripper.action's result.
enum class MoveOutcome : uint8_t {
  kReached = 0,  ///< at the target
  kContact = 1,  ///< stopped by contact (stop_on_contact, or the force limit was exceeded)
  kBlocked = 2,  ///< could not make progress
  kFailed = 3,   ///< invalid goal or backend error (the grasp aborts with MOTION_FAILED)
};
const char* moveOutcomeName(MoveOutcome outcome);

/// Result of HandMotion::moveHand(), mirroring MoveGripper.action's result.
struct MoveResult {
  MoveOutcome outcome = MoveOutcome::kFailed;
  std::string message;
  std::string contact_link;  ///< link that touched, when outcome is kContact (informational)
  double contact_force = 0;  ///< N (informational)
};

/// Result of HandMotion::commandGripper(), mirroring GripperCommand.action's result.
struct GripperResult {
  bool ok = false;  ///< false: the command could not be executed (backend error, action aborted); see message
  std::string message;
  double position = 0;   ///< m, final gap
  double effort = 0;     ///< N, final squeeze force
  bool stalled = false;  ///< the fingers stopped moving before reaching the target (something in the hand)
  bool reached_goal = false;
};

/**
 * @brief Blocking hand and gripper motion. All poses are of the gripper frame G in the world frame (the frame of
 * the goal). Every call returns when the motion has ended.
 */
class HandMotion {
 public:
  virtual ~HandMotion() = default;
  /**
   * @brief Moves G to @p target_G_in_world at @p speed (m/s). With @p stop_on_contact the motion stops as soon as
   * a fingertip or palm contact exceeds @p max_contact_force (N, always > 0 from the grasp); without it the force
   * limit still applies.
   */
  virtual MoveResult moveHand(const Eigen::Isometry3d& target_G_in_world, double speed, bool stop_on_contact,
                              double max_contact_force) = 0;
  /// Drives the finger gap to @p gap (m) squeezing with at most @p max_effort (N, always > 0 from the grasp).
  virtual GripperResult commandGripper(double gap, double max_effort) = 0;
  /// Current pose of G in the world frame.
  virtual Eigen::Isometry3d handPose() = 0;
  /// Current finger gap (m).
  virtual double gripperGap() = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// Sensor interface
// ---------------------------------------------------------------------------------------------------------------

/// Raw readings of both fingertips at one instant (the PR2's l_finger_tip / r_finger_tip arrays, 22 cells each).
struct PressureSample {
  double stamp = 0;  ///< s, the sample's own time stamp (the state machine's only clock)
  std::vector<int16_t> left, right;
};

/**
 * @brief Source of raw pressure samples. The state machine owns the ContactDetector and feeds it every sample in
 * order, so debouncing, drift tracking and zeroing see the whole stream; the source only queues.
 */
class TouchSource {
 public:
  virtual ~TouchSource() = default;
  /**
   * @brief Blocks until a sample arrives that was received after this call began, or until @p timeout (s) passes.
   * Appends to @p samples, oldest first, every sample received since the previous call (those received before
   * this call too). Returns false on timeout; samples already queued are appended even then.
   *
   * The guarantee of one sample newer than the call is what makes a reading taken after a blocking motion fresh.
   */
  virtual bool waitForSamples(double timeout, std::vector<PressureSample>* samples) = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// Parameters, goal, result
// ---------------------------------------------------------------------------------------------------------------

/// Parameters. Defaults are the original's (PR2 software of 2010, design notes section 4) unless marked "ours".
struct ReactiveParams {
  ContactParams contact;  ///< contact detection on the pads

  // Approach (design notes 4.1).
  double approach_step = 0.005;   ///< m, length of one guarded step; contacts are checked after each
  double approach_speed = 0.05;   ///< m/s, guarded moves (ours)
  double move_speed = 0.1;        ///< m/s, free moves: to the pregrasp, backing off (ours)
  double back_off = 0.03;         ///< m, back along the approach after a single-finger contact
  double side_step = 0.015;       ///< m, sideways (along +-Gy, orthogonal to the approach) towards that finger
  int max_approach_tries = 5;     ///< back-off-and-side-step retries per approach (0: stop at the first contact)
  double side_step_shrink = 0.5;  ///< side step factor once both fingers have touched (original: halve)
  /// Ours: a fingertip contact while the fingers are open less than max_gap - side_step first opens them to max_gap
  /// (after the back-off, without a side step). The planner's opening is the width of the points it saw, which a
  /// partial view makes narrower than the object: on the upright tea box seen from the side, 3.3 cm planned for its
  /// 7.5 cm face, and 1.5 cm side steps never cleared it. Side steps follow if a finger still touches.
  bool widen_on_contact = true;
  double goal_tolerance = 0.01;  ///< m, a stop this close to the goal along the approach counts as arrived
  double max_approach_angle = 1.0471975511965976;  ///< rad, approach at most this far off Gx (ours: 60 deg)

  // Compliant close (design notes 4.2).
  double close_step = 0.001;        ///< m of gap per close step
  double close_step_period = 0.05;  ///< s of sample time per close step (about 1 mm per 0.05 s)
  double close_effort = 50.0;       ///< N, squeeze limit while closing (original close force), <= goal force
  int max_close_stall_steps = 3;    ///< close steps without progress that end the close (ours)

  // Adjust (design notes 4.3).
  double adjust_forward = 0.02;  ///< m along Gx when the deepest pad contact is too near the tip
  /// m along +-Gz when only one outer pad column touches. Ours: about one column pitch (5.6 mm); the original's
  /// 15 mm carries a can's contact line, which is narrower than a column, from one outer column past the other, up to
  /// the fingertip's edge, where the squeeze pushes the can out.
  double adjust_shift = 0.007;
  /// Shift factor each time the contact flips to the other outer column (ours; 1 = the original's fixed shift).
  /// On a cylinder the contact line is narrower than a column pitch, so a fixed 15 mm shift oscillates around it.
  double adjust_shift_shrink = 0.5;
  int max_adjust_tries = 3;  ///< adjustments before closing firmly anyway
  int min_contact_row = 1;   ///< the deepest pad contact must reach this row (0 tip .. 4 palm)

  // Firm close and retry.
  double firm_close_effort = 50.0;   ///< N, squeeze of the firm close (original close force), <= goal force
  double firm_close_settle = 0.25;   ///< s of sample time the pads settle after the firm close (ours)
  double side_grasp_forward = 0.06;  ///< m, goal moved along the approach for the retry of a side grasp
  double top_grasp_forward = 0.03;   ///< m, ... of a top grasp
  int grasp_tries = 2;               ///< whole approach-close-adjust attempts (original: the first and one retry)

  // Verdict.
  double empty_gap = 0.0;         ///< m, the gap of the closed gripper with nothing between the fingers
  double min_object_gap = 0.002;  ///< m above empty_gap that counts as something between the fingers
  double max_gap = 0.09;          ///< m, the widest opening

  // Sensor health.
  double sample_timeout = 0.5;  ///< s, longest wait for a pressure sample before no / stale data (ours)

  /// Empty if the parameters are usable, else what is wrong (the first problem found).
  std::string validate() const;
};

/// Phases, with the values of ReactiveGrasp.action's feedback.
enum class Phase : uint8_t { kApproach = 0, kClose = 1, kAdjust = 2, kFirmClose = 3, kVerdict = 4 };
const char* phaseName(Phase phase);

/// Error codes, with the values of ReactiveGrasp.action's result.
enum class ErrorCode : int32_t {
  kSuccess = 0,
  kNoPressureData = 1,
  kStalePressureData = 2,
  kBadPressureData = 3,  ///< wrong number of cells, all-zero pads, non-monotonic stamps
  kMotionFailed = 4,
  kObjectLost = 5,  ///< no object between the pads after the firm close
  kPreempted = 6,
  kInvalidGoal = 7,
};
const char* errorCodeName(ErrorCode code);

/// What to grasp (ReactiveGrasp.action's goal, in the world frame).
struct ReactiveGoal {
  Eigen::Isometry3d grasp_pose = Eigen::Isometry3d::Identity();  ///< pose of G at the grasp, world
  /// Direction of the approach, world; any finite non-zero length is normalised; zero means along G's x axis.
  /// Must lie within ReactiveParams::max_approach_angle of Gx (the fingertips lead).
  Eigen::Vector3d approach_direction = Eigen::Vector3d::Zero();
  double approach_distance = 0.1;  ///< m, the pregrasp is this far back along the approach (> 0)
  double gripper_opening = 0.09;   ///< m, gap during the approach, (empty_gap + min_object_gap, max_gap]
  double max_contact_force = 0;    ///< N, never squeeze or push harder than this; must be set (> 0)
  bool side_grasp = false;         ///< true: the retry moves the goal side_grasp_forward, else top_grasp_forward
};

/// Goal of adjustGrasp() (AdjustGraspContacts.srv) from a closed grasp at the current hand pose.
struct AdjustGoal {
  bool side_grasp = false;
  double max_contact_force = 0;   ///< N, must be set (> 0)
  double gripper_opening = 0.09;  ///< m, gap the fingers open to before an adjustment or the retry
  Eigen::Vector3d approach_direction = Eigen::Vector3d::Zero();  ///< world; zero: the current hand's Gx
};

/// Feedback, sent at every phase change and retry.
struct ReactiveFeedback {
  Phase phase = Phase::kApproach;
  int attempt = 0;        ///< retry counter within the phase (side steps, adjustments)
  int grasp_attempt = 0;  ///< 0 first attempt, 1 the retry with the goal moved forward
};

/// Events of the log (for tests, diagnostics and the ROS layer's messages).
enum class GraspEvent {
  kPregrasp,                ///< moved to the pregrasp
  kGoalReached,             ///< the approach reached its goal without a contact
  kWithinGoalTolerance,     ///< stopped by a contact within goal_tolerance of the goal: counts as arrived
  kObstacleStop,            ///< the backend stopped the approach without a fingertip contact (palm, blocked)
  kBothFingersTouched,      ///< both fingertips touched during the approach: close from there
  kFingerContact,           ///< one fingertip touched (detail "left" / "right")
  kSideStepShrunk,          ///< both fingers have touched: value = new side step (m)
  kBackOff,                 ///< value = distance (m)
  kSideStep,                ///< value = signed step along +Gy (m)
  kWidened,                 ///< a fingertip touched with the fingers part open: opened to value (m)
  kApproachTriesExhausted,  ///< ran out of side steps: close anyway, the verdict tells
  kFirstTouch,              ///< compliant close: one pad touched first (detail "left" / "right"), value = gap
  kBothTouch,               ///< compliant close: both pads touch, value = gap
  kClosedEmpty,             ///< compliant close: closed without a second touch, value = gap
  kCloseStalled,            ///< compliant close: the fingers stopped without both pads touching, value = gap
  kGapTooSmall,             ///< adjust: nothing between the fingers, value = gap
  kContactsCentred,         ///< adjust: the contacts need no adjustment
  kNoPadContact,            ///< adjust: something holds the gap open but no pad senses it
  kAdjustForward,           ///< value = m along Gx
  kAdjustShift,             ///< value = signed m along Gz
  kAdjustTriesExhausted,    ///< close firmly anyway
  kFirmClose,               ///< value = effort (N)
  kGoalMovedForward,        ///< retry: value = m along the approach
  kVerdict,                 ///< detail = the verdict's message
};
const char* graspEventName(GraspEvent event);

/// One log entry.
struct GraspLogEntry {
  GraspEvent event;
  Phase phase;
  int attempt;        ///< the phase's retry counter when it happened
  int grasp_attempt;  ///< 0 first attempt, 1 the retry
  double value;       ///< see GraspEvent
  std::string detail;
};

/// Outcome (ReactiveGrasp.action's result, plus the log).
struct ReactiveResult {
  /// True only if both pads touch and the gap is above empty_gap + min_object_gap at the end.
  bool success = false;
  ErrorCode error_code = ErrorCode::kInvalidGoal;
  std::string error_message;                                     ///< what happened (also set on success)
  Eigen::Isometry3d final_pose = Eigen::Isometry3d::Identity();  ///< hand pose at the end, world
  double gripper_opening = 0;                                    ///< m, gap at the end
  std::vector<uint8_t> l_touching_cells, r_touching_cells;       ///< cells in contact at the end
  int grasp_attempts = 0;                                        ///< attempts made (1 or 2 by default)
  std::vector<GraspLogEntry> log;
  /// Number of log entries of @p event (convenience for tests and diagnostics).
  int count(GraspEvent event) const;
  /// The log on one line ("approach#0 finger contact 0.031 left; ..."), for the server's log output: the steps
  /// that led to a failed grasp are what a user needs to see to tell a bad plan from a slipping object.
  std::string logSummary() const;
};

/// What the pad contacts call for (design notes 4.3).
struct ContactAssessment {
  bool left_pad = false, right_pad = false;  ///< pad cells (7-21) touch on that finger
  bool forward = false;  ///< the deepest pad contact (over both fingers) is nearer the tip than min_contact_row
  int shift = 0;         ///< +1 / -1: only the outer pad column on the +Gz / -Gz side touches (both fingers)
  bool front() const { return left_pad || right_pad; }
  bool centred() const { return front() && !forward && shift == 0; }
};

/**
 * @brief Assesses the pad contacts of both fingers. Columns are compared by the side of G they lie on: the left
 * pad's column 0 and the right pad's column 2 are on +Gz (FingertipLayout: the right pad mirrors y and z).
 */
ContactAssessment assessContacts(const FingerContact& left, const FingerContact& right, int min_contact_row);

// ---------------------------------------------------------------------------------------------------------------
// The state machine
// ---------------------------------------------------------------------------------------------------------------

/**
 * @brief The reactive grasp. Deterministic: it never sleeps; time is the pressure samples' stamps, and motion
 * calls block. Keeps its ContactDetector between calls, so compliantClose() followed by adjustGrasp() share a
 * baseline. Not thread-safe: one call at a time.
 */
class ReactiveGrasp {
 public:
  using FeedbackFn = std::function<void(const ReactiveFeedback&)>;
  /// Polled before every motion command and every sample wait; true aborts with PREEMPTED, leaving the hand as is.
  using PreemptFn = std::function<bool()>;

  explicit ReactiveGrasp(const ReactiveParams& params = ReactiveParams());

  /**
   * @brief The whole grasp: checks the pressure stream, moves to the pregrasp, opens, zeroes the pads, then up to
   * grasp_tries times: guarded approach, compliant close, adjust, firm close; a bad result (nothing held, or the
   * contacts still call for an adjustment) retries once with the goal moved forward along the approach. Invalid
   * goals or parameters return INVALID_GOAL without moving.
   */
  ReactiveResult run(const ReactiveGoal& goal, HandMotion& motion, TouchSource& touch,
                     const FeedbackFn& feedback = FeedbackFn(), const PreemptFn& preempt = PreemptFn());

  /**
   * @brief Compliant close from the current pose (CompliantClose.srv): zeroes the pads (they must be free), closes
   * until both pads touch or the gap closes. Success as in run(); no firm close.
   */
  ReactiveResult compliantClose(double max_contact_force, HandMotion& motion, TouchSource& touch,
                                const FeedbackFn& feedback = FeedbackFn(), const PreemptFn& preempt = PreemptFn());

  /**
   * @brief Adjust from a closed grasp at the current pose (AdjustGraspContacts.srv): adjust, firm close, and the
   * retry with the goal moved forward as in run(). Uses the baseline of a previous run() or compliantClose(); if
   * there is none, it first opens, zeroes and closes compliantly.
   */
  ReactiveResult adjustGrasp(const AdjustGoal& goal, HandMotion& motion, TouchSource& touch,
                             const FeedbackFn& feedback = FeedbackFn(), const PreemptFn& preempt = PreemptFn());

  /// Empty if @p goal is usable with these parameters, else what is wrong.
  std::string validateGoal(const ReactiveGoal& goal) const;

  const ReactiveParams& params() const { return params_; }
  /// The contact state of the last sample processed.
  const ContactDetector& contacts() const { return detector_; }

 private:
  struct Session;

  ReactiveParams params_;
  std::string params_error_;
  ContactDetector detector_;
};

}  // namespace reactive_tactile
