#include "reactive_tactile/reactive_grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace reactive_tactile {

const char* moveOutcomeName(MoveOutcome outcome) {
  switch (outcome) {
    case MoveOutcome::kReached:
      return "REACHED";
    case MoveOutcome::kContact:
      return "CONTACT";
    case MoveOutcome::kBlocked:
      return "BLOCKED";
    case MoveOutcome::kFailed:
      return "FAILED";
  }
  return "unknown";
}

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kApproach:
      return "approach";
    case Phase::kClose:
      return "close";
    case Phase::kAdjust:
      return "adjust";
    case Phase::kFirmClose:
      return "firm close";
    case Phase::kVerdict:
      return "verdict";
  }
  return "unknown";
}

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kSuccess:
      return "SUCCESS";
    case ErrorCode::kNoPressureData:
      return "NO_PRESSURE_DATA";
    case ErrorCode::kStalePressureData:
      return "STALE_PRESSURE_DATA";
    case ErrorCode::kBadPressureData:
      return "BAD_PRESSURE_DATA";
    case ErrorCode::kMotionFailed:
      return "MOTION_FAILED";
    case ErrorCode::kObjectLost:
      return "OBJECT_LOST";
    case ErrorCode::kPreempted:
      return "PREEMPTED";
    case ErrorCode::kInvalidGoal:
      return "INVALID_GOAL";
  }
  return "unknown";
}

const char* graspEventName(GraspEvent event) {
  switch (event) {
    case GraspEvent::kPregrasp:
      return "pregrasp";
    case GraspEvent::kGoalReached:
      return "goal reached";
    case GraspEvent::kWithinGoalTolerance:
      return "within goal tolerance";
    case GraspEvent::kObstacleStop:
      return "obstacle stop";
    case GraspEvent::kBothFingersTouched:
      return "both fingers touched";
    case GraspEvent::kFingerContact:
      return "finger contact";
    case GraspEvent::kSideStepShrunk:
      return "side step shrunk";
    case GraspEvent::kBackOff:
      return "back off";
    case GraspEvent::kSideStep:
      return "side step";
    case GraspEvent::kWidened:
      return "widened";
    case GraspEvent::kApproachTriesExhausted:
      return "approach tries exhausted";
    case GraspEvent::kFirstTouch:
      return "first touch";
    case GraspEvent::kBothTouch:
      return "both touch";
    case GraspEvent::kClosedEmpty:
      return "closed empty";
    case GraspEvent::kCloseStalled:
      return "close stalled";
    case GraspEvent::kGapTooSmall:
      return "gap too small";
    case GraspEvent::kContactsCentred:
      return "contacts centred";
    case GraspEvent::kNoPadContact:
      return "no pad contact";
    case GraspEvent::kAdjustForward:
      return "adjust forward";
    case GraspEvent::kAdjustShift:
      return "adjust shift";
    case GraspEvent::kAdjustTriesExhausted:
      return "adjust tries exhausted";
    case GraspEvent::kFirmClose:
      return "firm close";
    case GraspEvent::kGoalMovedForward:
      return "goal moved forward";
    case GraspEvent::kVerdict:
      return "verdict";
  }
  return "unknown";
}

int ReactiveResult::count(GraspEvent event) const {
  return static_cast<int>(
      std::count_if(log.begin(), log.end(), [&](const GraspLogEntry& e) { return e.event == event; }));
}

std::string ReactiveResult::logSummary() const {
  std::ostringstream s;
  s.precision(3);
  for (size_t i = 0; i < log.size(); ++i) {
    const GraspLogEntry& e = log[i];
    if (i > 0) s << "; ";
    if (e.grasp_attempt > 0) s << "retry ";
    s << phaseName(e.phase) << '#' << e.attempt << ' ' << graspEventName(e.event);
    if (e.value != 0) s << ' ' << e.value;
    if (!e.detail.empty()) s << ' ' << e.detail;
  }
  return s.str();
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

struct Status {
  ErrorCode code = ErrorCode::kSuccess;
  std::string message;
  bool ok() const { return code == ErrorCode::kSuccess; }
};

Status fail(ErrorCode code, std::string message) { return Status{code, std::move(message)}; }

#define RETURN_IF_ERROR(expr)          \
  do {                                 \
    Status status_ = (expr);           \
    if (!status_.ok()) return status_; \
  } while (0)

/// +1 / -1 / 0: the side of G's z axis pad column @p column of @p finger lies on. Taken from the layout, whose
/// fingertip frames are parallel to G (the simulator's URDF and the PR2's), so the right pad's columns run the
/// other way round.
int columnSide(Finger finger, int column) {
  const float z = FingertipLayout::get(finger).cell(FingertipLayout::padCell(0, column)).centre.z();
  return z > 1e-4f ? 1 : (z < -1e-4f ? -1 : 0);
}

/// A guarded move stops on the tip, side and back cells: those face away from the space between the fingers, so
/// a touch there is something in the way. Pad contacts mean the object is between the fingers: keep going.
bool blocksApproach(const FingerContact& c) {
  return c.touches(Region::kTip) || c.touches(Region::kSide) || c.touches(Region::kBack);
}

std::vector<uint8_t> touchingCells(const FingerContact& c) {
  std::vector<uint8_t> cells;
  for (int i = 0; i < kCellsPerFinger; ++i) {
    if (c.cell[i]) cells.push_back(static_cast<uint8_t>(i));
  }
  return cells;
}

/// Empty, or what is wrong; @p dir receives the unit approach direction (world).
std::string resolveDirection(const Eigen::Vector3d& requested, const Eigen::Matrix3d& orientation, double max_angle,
                             Eigen::Vector3d* dir) {
  if (!requested.allFinite()) return "approach direction is not finite";
  const double n = requested.norm();
  if (n == 0.0) {
    *dir = orientation.col(0);
  } else if (n < 1e-6) {
    return "approach direction is too short (" + num(n) + ") to define a direction; zero means along Gx";
  } else {
    *dir = requested / n;
  }
  // The guarded approach relies on the fingertips leading; far off Gx the side step along Gy degenerates too.
  const double angle = std::acos(std::clamp(dir->dot(orientation.col(0)), -1.0, 1.0));
  if (angle > max_angle + 1e-9) {
    return "approach direction is " + num(angle * 180.0 / M_PI) + " deg off the gripper's x axis (at most " +
           num(max_angle * 180.0 / M_PI) + ")";
  }
  return {};
}

std::string checkForce(double force) {
  if (!std::isfinite(force) || force <= 0) return "max_contact_force must be finite and > 0 N, got " + num(force);
  return {};
}

std::string checkOpening(double opening, const ReactiveParams& p) {
  const double low = p.empty_gap + p.min_object_gap;
  if (!std::isfinite(opening) || opening <= low || opening > p.max_gap + 1e-9) {
    return "gripper_opening " + num(opening) + " m is outside (" + num(low) + ", " + num(p.max_gap) + "] m";
  }
  return {};
}

}  // namespace

std::string ReactiveParams::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
  const std::pair<bool, const char*> checks[] = {
      {positive(approach_step), "approach_step must be > 0 m"},
      {positive(approach_speed), "approach_speed must be > 0 m/s"},
      {positive(move_speed), "move_speed must be > 0 m/s"},
      {non_negative(back_off), "back_off must be >= 0 m"},
      {positive(side_step), "side_step must be > 0 m"},
      {max_approach_tries >= 0, "max_approach_tries must be >= 0"},
      {std::isfinite(side_step_shrink) && side_step_shrink > 0 && side_step_shrink <= 1,
       "side_step_shrink must be in (0, 1]"},
      {non_negative(goal_tolerance), "goal_tolerance must be >= 0 m"},
      {std::isfinite(max_approach_angle) && max_approach_angle > 0 && max_approach_angle <= M_PI / 2 + 1e-12,
       "max_approach_angle must be in (0, pi/2] rad"},
      {positive(close_step) && close_step < max_gap, "close_step must be in (0, max_gap) m"},
      {positive(close_step_period), "close_step_period must be > 0 s"},
      {positive(close_effort), "close_effort must be > 0 N"},
      {max_close_stall_steps >= 1, "max_close_stall_steps must be >= 1"},
      {non_negative(adjust_forward), "adjust_forward must be >= 0 m"},
      {non_negative(adjust_shift), "adjust_shift must be >= 0 m"},
      {std::isfinite(adjust_shift_shrink) && adjust_shift_shrink > 0 && adjust_shift_shrink <= 1,
       "adjust_shift_shrink must be in (0, 1]"},
      {max_adjust_tries >= 0, "max_adjust_tries must be >= 0"},
      {min_contact_row >= 0 && min_contact_row < kPadRows, "min_contact_row must be in 0..4"},
      {positive(firm_close_effort), "firm_close_effort must be > 0 N"},
      {non_negative(firm_close_settle), "firm_close_settle must be >= 0 s"},
      {non_negative(side_grasp_forward), "side_grasp_forward must be >= 0 m"},
      {non_negative(top_grasp_forward), "top_grasp_forward must be >= 0 m"},
      {grasp_tries >= 1, "grasp_tries must be >= 1"},
      {non_negative(empty_gap), "empty_gap must be >= 0 m"},
      {non_negative(min_object_gap), "min_object_gap must be >= 0 m"},
      {positive(max_gap) && empty_gap + min_object_gap < max_gap, "max_gap must exceed empty_gap + min_object_gap"},
      {positive(sample_timeout), "sample_timeout must be > 0 s"},
      {contact.short_reset_samples >= 1 && contact.full_reset_samples >= 1, "contact reset samples must be >= 1"},
      {non_negative(contact.zero_sample_period), "contact.zero_sample_period must be >= 0 s"},
      {contact.edge_margin > 0 && contact.pad_margin > 0, "contact margins must be > 0 counts"},
      {non_negative(contact.drift_rate), "contact.drift_rate must be >= 0 counts/s"},
      {contact.debounce >= 1 && contact.release >= 1, "contact debounce and release must be >= 1"},
  };
  for (const auto& [ok, message] : checks) {
    if (!ok) return message;
  }
  return {};
}

ContactAssessment assessContacts(const FingerContact& left, const FingerContact& right, int min_contact_row) {
  ContactAssessment a;
  a.left_pad = left.touches(Region::kPad);
  a.right_pad = right.touches(Region::kPad);
  const int deepest = std::max(a.left_pad ? left.deepest_row : -1, a.right_pad ? right.deepest_row : -1);
  // Both fingers' contacts are too near the tip (a finger without pad contact does not hold the hand back).
  a.forward = a.front() && deepest < min_contact_row;
  bool plus = false, minus = false, centre = false;
  const std::pair<Finger, const FingerContact*> fingers[] = {{Finger::kLeft, &left}, {Finger::kRight, &right}};
  for (const auto& [finger, contact] : fingers) {
    for (int c = 0; c < kPadColumns; ++c) {
      if (!(contact->columns & (1u << c))) continue;
      const int side = columnSide(finger, c);
      plus |= side > 0;
      minus |= side < 0;
      centre |= side == 0;
    }
  }
  // A centre column touching on either finger is centred enough; contacts on both sides give no direction.
  if (!centre && plus != minus) a.shift = plus ? 1 : -1;
  return a;
}

// ---------------------------------------------------------------------------------------------------------------

/// One call's state: the interfaces, the goal's constants, and the steps of the grasp.
struct ReactiveGrasp::Session {
  Session(const ReactiveParams& params, ContactDetector& detector, HandMotion& hand_motion, TouchSource& source,
          const FeedbackFn& feedback, const PreemptFn& preempt, ReactiveResult& out, double force)
      : p(params),
        det(detector),
        motion(hand_motion),
        touch(source),
        feedback_fn(feedback),
        preempt_fn(preempt),
        result(out),
        max_force(force) {}

  const ReactiveParams& p;
  ContactDetector& det;
  HandMotion& motion;
  TouchSource& touch;
  const FeedbackFn& feedback_fn;
  const PreemptFn& preempt_fn;
  ReactiveResult& result;
  const double max_force;

  // Goal constants.
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  ///< of G, kept by every motion
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();             ///< unit approach direction, world
  double opening = 0;
  bool side_grasp = false;

  // Progress.
  bool seen_sample = false;
  Phase phase = Phase::kApproach;
  int attempt = 0;
  int grasp_attempt = 0;

  struct Stop {
    enum Kind { kReached, kFinger, kObstacle } kind = kReached;
    bool left = false, right = false;
    std::string detail;
  };
  enum class CloseOutcome { kBoth, kEmpty, kStalled };
  enum class AdjustOutcome { kEmpty, kCentred, kNoPad, kExhausted };

  void setPhase(Phase ph, int att) {
    phase = ph;
    attempt = att;
    if (feedback_fn) feedback_fn(ReactiveFeedback{ph, att, grasp_attempt});
  }

  void log(GraspEvent event, double value = 0, std::string detail = {}) {
    result.log.push_back(GraspLogEntry{event, phase, attempt, grasp_attempt, value, std::move(detail)});
  }

  std::string during() const { return std::string(" during ") + phaseName(phase); }

  Status checkPreempt() {
    if (preempt_fn && preempt_fn()) return fail(ErrorCode::kPreempted, "preempted" + during());
    return {};
  }

  bool holds(double gap) const { return gap > p.empty_gap + p.min_object_gap; }
  ContactAssessment assess() const {
    return assessContacts(det.finger(Finger::kLeft), det.finger(Finger::kRight), p.min_contact_row);
  }
  Eigen::Isometry3d poseAt(const Eigen::Vector3d& position) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = orientation;
    pose.translation() = position;
    return pose;
  }
  Eigen::Vector3d handPosition() { return motion.handPose().translation(); }

  /// Feeds the detector every queued sample until one newer than this call has arrived and the latest stamp is
  /// at least @p min_stamp (how the close keeps its pace without a clock of its own).
  Status fresh(double min_stamp = -kInf) {
    while (true) {
      RETURN_IF_ERROR(checkPreempt());
      std::vector<PressureSample> batch;
      const bool got = touch.waitForSamples(p.sample_timeout, &batch);
      for (const PressureSample& s : batch) {
        const std::string error = det.update(s.stamp, s.left, s.right);
        if (!error.empty()) return fail(ErrorCode::kBadPressureData, "bad pressure data" + during() + ": " + error);
        seen_sample = true;
      }
      if (!got || batch.empty()) {
        if (!seen_sample) {
          return fail(ErrorCode::kNoPressureData, "no pressure data within " + num(p.sample_timeout) + " s");
        }
        return fail(ErrorCode::kStalePressureData, "pressure data stopped" + during() + ": nothing for " +
                                                       num(p.sample_timeout) + " s after the sample at " +
                                                       num(det.lastStamp()) + " s");
      }
      if (det.lastStamp() >= min_stamp) return {};
    }
  }

  Status zero(ContactDetector::Reset kind) {
    det.reset(kind);
    while (!det.zeroed()) RETURN_IF_ERROR(fresh());
    return {};
  }

  Status move(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, MoveResult* out) {
    RETURN_IF_ERROR(checkPreempt());
    *out = motion.moveHand(target, speed, stop_on_contact, max_force);
    if (out->outcome == MoveOutcome::kFailed) {
      return fail(ErrorCode::kMotionFailed, "hand motion failed" + during() + ": " + out->message);
    }
    return {};
  }

  /// A move that must arrive (to the pregrasp, backing off).
  Status reach(const Eigen::Isometry3d& target, bool stop_on_contact, const char* what) {
    MoveResult r;
    RETURN_IF_ERROR(move(target, p.move_speed, stop_on_contact, &r));
    if (r.outcome != MoveOutcome::kReached) {
      return fail(ErrorCode::kMotionFailed, std::string("could not ") + what + ": " + moveOutcomeName(r.outcome) +
                                                (r.message.empty() ? "" : " (" + r.message + ")"));
    }
    return {};
  }

  /// Every gripper command goes through here: the effort is clamped to the goal's force limit.
  Status gripper(double gap, double effort, GripperResult* out) {
    RETURN_IF_ERROR(checkPreempt());
    *out = motion.commandGripper(gap, std::min(effort, max_force));
    if (!out->ok) return fail(ErrorCode::kMotionFailed, "gripper command failed" + during() + ": " + out->message);
    return {};
  }

  /// Opens to the goal's opening and re-zeroes (full: the pads may have been squeezed). With @p back_off the hand
  /// first backs off along the approach so that fingertips resting on something are not zeroed while touching.
  Status openAndZero(bool back_off) {
    GripperResult g;
    RETURN_IF_ERROR(gripper(opening, p.close_effort, &g));
    if (back_off && p.back_off > 0) {
      log(GraspEvent::kBackOff, p.back_off);
      RETURN_IF_ERROR(reach(poseAt(handPosition() - p.back_off * dir), false, "back off before re-zeroing"));
    }
    return zero(ContactDetector::Reset::kFull);
  }

  /// Straight move in approach_step steps, stopping on a blocking fingertip contact or when the backend stops.
  Status guardedMove(const Eigen::Isometry3d& target, Stop* stop) {
    *stop = Stop();
    const Eigen::Vector3d start = handPosition();
    const Eigen::Vector3d delta = target.translation() - start;
    const int steps = std::max(1, static_cast<int>(std::ceil(delta.norm() / p.approach_step - 1e-9)));
    for (int i = 1; i <= steps; ++i) {
      MoveResult r;
      RETURN_IF_ERROR(move(poseAt(start + delta * (static_cast<double>(i) / steps)), p.approach_speed, true, &r));
      RETURN_IF_ERROR(fresh());
      stop->left = blocksApproach(det.finger(Finger::kLeft));
      stop->right = blocksApproach(det.finger(Finger::kRight));
      if (stop->left || stop->right) {
        stop->kind = Stop::kFinger;
        return {};
      }
      if (r.outcome != MoveOutcome::kReached) {
        // The backend felt something the fingertip sensors did not (the palm, an unsensed link): stop there.
        stop->kind = Stop::kObstacle;
        stop->detail = std::string(moveOutcomeName(r.outcome)) + (r.contact_link.empty() ? "" : " " + r.contact_link) +
                       (r.message.empty() ? "" : ": " + r.message);
        return {};
      }
    }
    return {};
  }

  /// Design notes 4.1. Always ends with the hand where a close should start (or an error).
  Status approach(const Eigen::Isometry3d& goal) {
    setPhase(Phase::kApproach, 0);
    Eigen::Vector3d target = goal.translation();
    const Eigen::Vector3d gy = orientation.col(1);
    const Eigen::Vector3d side = (gy - gy.dot(dir) * dir).normalized();  // towards the left finger, _|_ approach
    double side_step = p.side_step;
    bool ever_left = false, ever_right = false;
    Stop stop;
    RETURN_IF_ERROR(guardedMove(poseAt(target), &stop));
    for (int tries = 0;;) {
      if (stop.kind == Stop::kReached) {
        log(GraspEvent::kGoalReached);
        return {};
      }
      const double short_of_goal = (target - handPosition()).dot(dir);  // overshooting is fine
      if (short_of_goal < p.goal_tolerance) {
        log(GraspEvent::kWithinGoalTolerance, short_of_goal, stop.detail);
        return {};
      }
      if (stop.kind == Stop::kObstacle) {
        log(GraspEvent::kObstacleStop, short_of_goal, stop.detail);
        return {};
      }
      if (p.widen_on_contact && p.max_gap - opening > p.side_step && tries < p.max_approach_tries) {
        log(GraspEvent::kFingerContact, short_of_goal, stop.left && stop.right ? "both" : stop.left ? "left" : "right");
        // Fingers part open landing on something: most likely an object wider than the planner saw. Opening them
        // moves both outwards by more than a side step would move one.
        setPhase(Phase::kApproach, ++tries);
        log(GraspEvent::kBackOff, p.back_off);
        RETURN_IF_ERROR(reach(poseAt(handPosition() - p.back_off * dir), false, "back off"));
        opening = p.max_gap;
        log(GraspEvent::kWidened, opening);
        GripperResult g;
        RETURN_IF_ERROR(gripper(opening, p.close_effort, &g));
        RETURN_IF_ERROR(zero(ContactDetector::Reset::kShort));
        ever_left = ever_right = false;  // touches of the narrower fingers say nothing of where the wider ones fit
        RETURN_IF_ERROR(guardedMove(poseAt(target), &stop));
        continue;
      }
      if (stop.left && stop.right) {
        log(GraspEvent::kBothFingersTouched, short_of_goal);
        return {};
      }
      log(GraspEvent::kFingerContact, short_of_goal, stop.left ? "left" : "right");
      // Once the object has been felt on both sides it lies between the two side-step positions: search finer.
      // (The original left the first contact out of this history; counting it is what "both have touched" says.)
      ever_left |= stop.left;
      ever_right |= stop.right;
      if (ever_left && ever_right) {
        side_step *= p.side_step_shrink;
        log(GraspEvent::kSideStepShrunk, side_step);
        ever_left = stop.left;
        ever_right = stop.right;
      }
      if (tries >= p.max_approach_tries) {
        // Like the original, close anyway from here; the verdict reports what came of it.
        log(GraspEvent::kApproachTriesExhausted, tries);
        return {};
      }
      setPhase(Phase::kApproach, ++tries);
      log(GraspEvent::kBackOff, p.back_off);
      RETURN_IF_ERROR(reach(poseAt(handPosition() - p.back_off * dir), false, "back off"));
      RETURN_IF_ERROR(zero(ContactDetector::Reset::kShort));     // the touch may have shifted the baseline
      const double step = (stop.left ? 1.0 : -1.0) * side_step;  // towards the finger that touched
      log(GraspEvent::kSideStep, step);
      target += step * side;
      RETURN_IF_ERROR(guardedMove(poseAt(handPosition() + step * side), &stop));
      if (stop.kind == Stop::kReached) RETURN_IF_ERROR(guardedMove(poseAt(target), &stop));
    }
  }

  /**
   * Design notes 4.2. Closes in close_step steps paced by the samples' stamps. Once one pad touches, each step
   * first moves the hand towards that finger by half the gap change, then closes: the touching finger lifts off
   * by half a step and returns to where it was, so it never pushes the object while the other finger comes in.
   */
  Status close(int att, CloseOutcome* out) {
    setPhase(Phase::kClose, att);
    RETURN_IF_ERROR(fresh());
    const double hand_speed = 0.5 * p.close_step / p.close_step_period;
    double gap = motion.gripperGap();
    int first = 0;  // +1 left touched first, -1 right
    double gap0 = 0;
    Eigen::Vector3d position0 = Eigen::Vector3d::Zero();
    int no_progress = 0;
    bool commanded_zero = false;
    while (true) {
      const bool l = det.finger(Finger::kLeft).touches(Region::kPad);
      const bool r = det.finger(Finger::kRight).touches(Region::kPad);
      if (l && r) {
        log(GraspEvent::kBothTouch, gap);
        *out = CloseOutcome::kBoth;
        return {};
      }
      if (first == 0 && (l || r)) {
        first = l ? 1 : -1;
        gap0 = gap;
        position0 = handPosition();
        log(GraspEvent::kFirstTouch, gap, l ? "left" : "right");
      }
      if (commanded_zero || no_progress >= p.max_close_stall_steps) {
        *out = holds(gap) ? CloseOutcome::kStalled : CloseOutcome::kEmpty;
        log(*out == CloseOutcome::kStalled ? GraspEvent::kCloseStalled : GraspEvent::kClosedEmpty, gap);
        return {};
      }
      const double target = std::max(0.0, gap - p.close_step);
      if (first != 0) {
        // Absolute from the first touch, so a step the gripper did not complete is not compensated twice.
        MoveResult m;
        RETURN_IF_ERROR(
            move(poseAt(position0 + first * 0.5 * (gap0 - target) * orientation.col(1)), hand_speed, false, &m));
        // CONTACT / BLOCKED: the other finger met the object on the way; the gripper step and the pads tell.
      }
      const double next_stamp = det.lastStamp() + p.close_step_period;
      GripperResult g;
      RETURN_IF_ERROR(gripper(target, p.close_effort, &g));
      commanded_zero = target <= 0;
      no_progress = gap - g.position < 0.25 * p.close_step ? no_progress + 1 : 0;
      gap = g.position;
      RETURN_IF_ERROR(fresh(next_stamp));
    }
  }

  /// Design notes 4.3, ending with the firm close unless nothing is between the fingers.
  Status adjust(AdjustOutcome* out) {
    double shift = p.adjust_shift;
    int last_side = 0;  // side of the previous shift
    for (int tries = 0;; ++tries) {
      setPhase(Phase::kAdjust, tries);
      RETURN_IF_ERROR(fresh());
      const double gap = motion.gripperGap();
      const ContactAssessment a = assess();
      if (!holds(gap)) {
        log(GraspEvent::kGapTooSmall, gap);
        *out = AdjustOutcome::kEmpty;
        return {};
      }
      if (a.centred()) {
        log(GraspEvent::kContactsCentred);
        *out = AdjustOutcome::kCentred;
        break;
      }
      if (!a.forward && a.shift == 0) {
        log(GraspEvent::kNoPadContact, gap);  // nothing says which way to move
        *out = AdjustOutcome::kNoPad;
        break;
      }
      if (tries >= p.max_adjust_tries) {
        log(GraspEvent::kAdjustTriesExhausted, tries);
        *out = AdjustOutcome::kExhausted;
        break;
      }
      Eigen::Vector3d target = handPosition();
      if (a.forward) {
        log(GraspEvent::kAdjustForward, p.adjust_forward);
        target += p.adjust_forward * orientation.col(0);
      }
      if (a.shift != 0) {
        // The contact flipped sides: the object's centre lies between the last two positions, so bisect.
        if (last_side != 0 && a.shift != last_side) shift *= p.adjust_shift_shrink;
        last_side = a.shift;
        log(GraspEvent::kAdjustShift, a.shift * shift);
        target += a.shift * shift * orientation.col(2);
      }
      RETURN_IF_ERROR(openAndZero(false));
      Stop stop;
      RETURN_IF_ERROR(guardedMove(poseAt(target), &stop));  // a fingertip contact: close from where it stopped
      CloseOutcome closed;
      RETURN_IF_ERROR(close(tries + 1, &closed));
    }
    setPhase(Phase::kFirmClose, 0);
    const double effort = std::min(p.firm_close_effort, max_force);
    log(GraspEvent::kFirmClose, effort);
    GripperResult g;
    RETURN_IF_ERROR(gripper(0.0, effort, &g));
    return fresh(det.lastStamp() + p.firm_close_settle);
  }

  /// Up to grasp_tries attempts; the first skips approach and close when @p start_closed.
  Status attempts(Eigen::Isometry3d target, bool start_closed) {
    for (grasp_attempt = 0;; ++grasp_attempt) {
      result.grasp_attempts = grasp_attempt + 1;
      if (!start_closed || grasp_attempt > 0) {
        RETURN_IF_ERROR(approach(target));
        CloseOutcome closed;
        RETURN_IF_ERROR(close(0, &closed));
      }
      AdjustOutcome adjusted;
      RETURN_IF_ERROR(adjust(&adjusted));
      const ContactAssessment a = assess();
      // Bad means nothing firmly between both pads, or the contact still at the tip: moving the goal along the
      // approach can fix those. A contact left on one outer column (an offset across the approach) it cannot fix,
      // and on a top grasp the deeper retry pushes the object with the palm: keep that grasp (ours; the original
      // retried on any off-centre contact).
      const bool good =
          adjusted != AdjustOutcome::kEmpty && holds(motion.gripperGap()) && a.left_pad && a.right_pad && !a.forward;
      if (good || grasp_attempt + 1 >= p.grasp_tries) return {};
      // Still bad after the firm close: the object is probably further along the approach than expected.
      const double forward = side_grasp ? p.side_grasp_forward : p.top_grasp_forward;
      log(GraspEvent::kGoalMovedForward, forward,
          "after gap " + num(motion.gripperGap()) + (a.left_pad ? ", left pad" : "") +
              (a.right_pad ? ", right pad" : "") + (a.forward ? ", contact at the tip" : ""));
      target = poseAt(handPosition() + forward * dir);
      RETURN_IF_ERROR(openAndZero(true));
    }
  }

  /// The truth: success only with both pads touching and something holding the gap open.
  Status verdict() {
    setPhase(Phase::kVerdict, 0);
    RETURN_IF_ERROR(fresh());
    const double gap = motion.gripperGap();
    const ContactAssessment a = assess();
    Status s;
    if (!holds(gap)) {
      s = fail(ErrorCode::kObjectLost,
               "gap " + num(gap) + " m <= " + num(p.empty_gap + p.min_object_gap) + " m: nothing between the fingers");
    } else if (!a.left_pad || !a.right_pad) {
      s = fail(ErrorCode::kObjectLost, std::string(a.left_pad    ? "only the left pad touches"
                                                   : a.right_pad ? "only the right pad touches"
                                                                 : "no pad touches") +
                                           " although the gap is " + num(gap) + " m");
    } else {
      s.message = "both pads touch, gap " + num(gap) + " m" +
                  (a.centred() ? std::string() : std::string("; contacts still off-centre after the adjustments"));
    }
    log(GraspEvent::kVerdict, gap, s.message);
    return s;
  }
};

// ---------------------------------------------------------------------------------------------------------------

ReactiveGrasp::ReactiveGrasp(const ReactiveParams& params)
    : params_(params), params_error_(params.validate()), detector_(params.contact) {}

std::string ReactiveGrasp::validateGoal(const ReactiveGoal& goal) const {
  if (!params_error_.empty()) return "invalid parameters: " + params_error_;
  const Eigen::Matrix4d& m = goal.grasp_pose.matrix();
  if (!m.allFinite()) return "grasp pose is not finite";
  const Eigen::Matrix3d r = goal.grasp_pose.linear();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() < 0 ||
      !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    return "grasp pose rotation is not a rotation matrix";
  }
  Eigen::Vector3d dir;
  std::string error = resolveDirection(goal.approach_direction, r, params_.max_approach_angle, &dir);
  if (!error.empty()) return error;
  if (!std::isfinite(goal.approach_distance) || goal.approach_distance <= 0) {
    return "approach_distance must be finite and > 0 m, got " + num(goal.approach_distance);
  }
  error = checkOpening(goal.gripper_opening, params_);
  if (!error.empty()) return error;
  return checkForce(goal.max_contact_force);
}

namespace {
/// Fills the result's final state from the backend and the detector.
void finish(const Status& status, HandMotion& motion, const ContactDetector& detector, ReactiveResult* result) {
  result->success = status.ok();
  result->error_code = status.code;
  result->error_message = status.message;
  result->final_pose = motion.handPose();
  result->gripper_opening = motion.gripperGap();
  if (detector.zeroed()) {
    result->l_touching_cells = touchingCells(detector.finger(Finger::kLeft));
    result->r_touching_cells = touchingCells(detector.finger(Finger::kRight));
  }
}
}  // namespace

ReactiveResult ReactiveGrasp::run(const ReactiveGoal& goal, HandMotion& motion, TouchSource& touch,
                                  const FeedbackFn& feedback, const PreemptFn& preempt) {
  ReactiveResult result;
  const std::string error = validateGoal(goal);
  if (!error.empty()) {
    result.error_code = ErrorCode::kInvalidGoal;
    result.error_message = error;
    return result;
  }
  detector_ = ContactDetector(params_.contact);  // a new stream of stamps and a new baseline per grasp
  Session s(params_, detector_, motion, touch, feedback, preempt, result, goal.max_contact_force);
  s.orientation = goal.grasp_pose.linear();
  resolveDirection(goal.approach_direction, s.orientation, params_.max_approach_angle, &s.dir);
  s.opening = goal.gripper_opening;
  s.side_grasp = goal.side_grasp;
  const Status status = [&]() -> Status {
    s.setPhase(Phase::kApproach, 0);
    RETURN_IF_ERROR(s.fresh());  // the pressure stream is alive and sane before anything moves
    RETURN_IF_ERROR(
        s.reach(s.poseAt(goal.grasp_pose.translation() - goal.approach_distance * s.dir), true, "reach the pregrasp"));
    s.log(GraspEvent::kPregrasp, goal.approach_distance);
    RETURN_IF_ERROR(s.openAndZero(false));
    RETURN_IF_ERROR(s.attempts(goal.grasp_pose, false));
    return s.verdict();
  }();
  finish(status, motion, detector_, &result);
  return result;
}

ReactiveResult ReactiveGrasp::compliantClose(double max_contact_force, HandMotion& motion, TouchSource& touch,
                                             const FeedbackFn& feedback, const PreemptFn& preempt) {
  ReactiveResult result;
  std::string error = params_error_.empty() ? checkForce(max_contact_force) : "invalid parameters: " + params_error_;
  if (!error.empty()) {
    result.error_code = ErrorCode::kInvalidGoal;
    result.error_message = error;
    return result;
  }
  Session s(params_, detector_, motion, touch, feedback, preempt, result, max_contact_force);
  const Status status = [&]() -> Status {
    const Eigen::Isometry3d hand = motion.handPose();
    if (!hand.matrix().allFinite()) return fail(ErrorCode::kMotionFailed, "the hand pose is not finite");
    s.orientation = hand.linear();
    s.dir = s.orientation.col(0);
    s.setPhase(Phase::kClose, 0);
    RETURN_IF_ERROR(s.zero(ContactDetector::Reset::kShort));
    Session::CloseOutcome closed;
    RETURN_IF_ERROR(s.close(0, &closed));
    result.grasp_attempts = 1;
    return s.verdict();
  }();
  finish(status, motion, detector_, &result);
  return result;
}

ReactiveResult ReactiveGrasp::adjustGrasp(const AdjustGoal& goal, HandMotion& motion, TouchSource& touch,
                                          const FeedbackFn& feedback, const PreemptFn& preempt) {
  ReactiveResult result;
  std::string error =
      params_error_.empty() ? checkForce(goal.max_contact_force) : "invalid parameters: " + params_error_;
  if (error.empty()) error = checkOpening(goal.gripper_opening, params_);
  const Eigen::Isometry3d hand = motion.handPose();
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();
  if (error.empty() && !hand.matrix().allFinite()) error = "the hand pose is not finite";
  if (error.empty()) error = resolveDirection(goal.approach_direction, hand.linear(), params_.max_approach_angle, &dir);
  if (!error.empty()) {
    result.error_code = ErrorCode::kInvalidGoal;
    result.error_message = error;
    return result;
  }
  Session s(params_, detector_, motion, touch, feedback, preempt, result, goal.max_contact_force);
  s.orientation = hand.linear();
  s.dir = dir;
  s.opening = goal.gripper_opening;
  s.side_grasp = goal.side_grasp;
  const Status status = [&]() -> Status {
    s.setPhase(Phase::kAdjust, 0);
    if (!detector_.zeroed()) {
      // No baseline to judge the contacts by: take one with the fingers open, then close around the object.
      RETURN_IF_ERROR(s.openAndZero(false));
      Session::CloseOutcome closed;
      RETURN_IF_ERROR(s.close(0, &closed));
    }
    RETURN_IF_ERROR(s.attempts(hand, true));
    return s.verdict();
  }();
  finish(status, motion, detector_, &result);
  return result;
}

#undef RETURN_IF_ERROR

}  // namespace reactive_tactile
