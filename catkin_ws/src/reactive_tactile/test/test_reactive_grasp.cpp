#include "reactive_tactile/reactive_grasp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

using namespace reactive_tactile;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Axis-aligned box in the goal frame (G at the grasp pose; the hand never rotates, so also in G's axes).
struct Box {
  Eigen::Vector3d min, max;
  Box shifted(const Eigen::Vector3d& d) const { return {min + d, max + d}; }
};

bool overlaps(const Box& a, const Box& b) {
  constexpr double kTol = 1e-7;  // touching is not overlapping
  for (int i = 0; i < 3; ++i) {
    if (a.min[i] >= b.max[i] - kTol || b.min[i] >= a.max[i] - kTol) return false;
  }
  return true;
}

// Gripper geometry in G, as pr2_sim_bullet's URDF: fingertip links at (0.154, +-(gap/2 + 0.015), 0), parallel to
// G, each 0.032 long (x), 0.015 thick (y), 0.023 tall (z), the pad face at gap/2 from the centre plane.
constexpr double kTipX0 = 0.154, kTipX1 = 0.186, kThickness = 0.015, kHalfHeight = 0.0115;
Box fingerBox(Finger f, double gap) {
  if (f == Finger::kLeft) return {{kTipX0, gap / 2, -kHalfHeight}, {kTipX1, gap / 2 + kThickness, kHalfHeight}};
  return {{kTipX0, -gap / 2 - kThickness, -kHalfHeight}, {kTipX1, -gap / 2, kHalfHeight}};
}
Eigen::Vector3d fingertipOrigin(Finger f, double gap) {
  return {kTipX0, (f == Finger::kLeft ? 1 : -1) * (gap / 2 + 0.015), 0};
}
const Box kPalm{{0.04, -0.045, -0.026}, {0.138, 0.045, 0.026}};

Eigen::Isometry3d sidePose() {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(0.6, 0.1, 0.8);
  return p;
}

/// A top grasp whose axes match no world axis with its sign: Gx = -Wz (down), Gy = -Wx, Gz = Wy.
Eigen::Isometry3d topPose() {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, 0, -1);
  r.col(1) = Eigen::Vector3d(-1, 0, 0);
  r.col(2) = Eigen::Vector3d(0, 1, 0);
  p.linear() = r;
  p.translation() = Eigen::Vector3d(0.5, -0.1, 0.9);
  return p;
}

/**
 * @brief Scripted world: static boxes, a hand that stops where a guarded move would make it penetrate one, coupled
 * fingers that stall on contact, and pads whose cells under a contact patch read 1.5 N above their offsets (raw
 * int16 counts through the real ContactDetector). Each waitForSamples() is one sample 0.02 s after the last.
 */
class FakeWorld : public HandMotion, public TouchSource {
 public:
  enum class Fault { kNone, kNoData, kStop, kWrongCount, kAllZero, kOldStamp };

  struct MoveCall {
    Eigen::Vector3d from, target, to;  // goal frame
    double speed;
    bool stop_on_contact;
    double force;
    MoveOutcome outcome;
  };
  struct GripCall {
    double from, target, to, effort;
    bool stalled;
    Eigen::Vector3d hand;  // goal frame
    double stamp;          // of the last sample taken before the command
  };

  explicit FakeWorld(const Eigen::Isometry3d& goal) : goal_(goal) {}

  // Scene and scripted faults.
  std::vector<Box> objects;
  Eigen::Vector3d hand{-0.15, 0, 0};  ///< G origin, goal frame
  double gap = 0;
  double stall_below = -1;  ///< the gripper cannot close below this (something on an unsensed part)
  /// Counts a cell keeps reading above its offset once it has been pressed (the pads creep): above the 125-count
  /// edge margin and above half the 225-count pad margin, so only re-zeroing clears it.
  double creep = 200;
  int fail_move_at = -1, block_move_at = -1, fail_gripper_at = -1;
  Fault fault = Fault::kNone;  ///< kNoData from the start; the others from the first closing gripper command
  bool fault_active = false;

  // Records.
  std::vector<MoveCall> moves;
  std::vector<GripCall> grips;
  int waits = 0;
  int rotation_changes = 0;

  const Eigen::Isometry3d& goal() const { return goal_; }
  Eigen::Vector3d toGoal(const Eigen::Vector3d& world) const {
    return goal_.linear().transpose() * (world - goal_.translation());
  }
  /// Inner (pad) face of a finger along Gy, goal frame.
  static double padFace(Finger f, const Eigen::Vector3d& h, double g) {
    return h.y() + (f == Finger::kLeft ? 0.5 : -0.5) * g;
  }

  MoveResult moveHand(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, double force) override {
    if (!target.linear().isApprox(goal_.linear(), 1e-9)) ++rotation_changes;
    const int index = static_cast<int>(moves.size());
    MoveCall call{hand, toGoal(target.translation()), hand, speed, stop_on_contact, force, MoveOutcome::kReached};
    MoveResult r;
    if (index == fail_move_at) {
      r.outcome = MoveOutcome::kFailed;
      r.message = "scripted controller error";
    } else if (index == block_move_at) {
      r.outcome = MoveOutcome::kBlocked;
      r.message = "scripted: no progress";
    } else {
      std::string link;
      const Eigen::Vector3d from = hand;
      const double f = sweep([&](double s) { return collides(from + s * (call.target - from), gap, &link); });
      hand = from + f * (call.target - from);
      if (f < 1.0) {
        r.outcome = stop_on_contact ? MoveOutcome::kContact : MoveOutcome::kBlocked;
        r.contact_link = link;
        r.contact_force = force;
      } else {
        r.outcome = MoveOutcome::kReached;
      }
    }
    call.to = hand;
    call.outcome = r.outcome;
    moves.push_back(call);
    queueSample();  // the pads were sampled while the hand moved
    return r;
  }

  GripperResult commandGripper(double target, double effort) override {
    const int index = static_cast<int>(grips.size());
    GripCall call{gap, target, gap, effort, false, hand, t_};
    GripperResult r;
    if (index == fail_gripper_at) {
      r.ok = false;
      r.message = "scripted gripper error";
      grips.push_back(call);
      return r;
    }
    if (target < gap - 1e-9 && fault != Fault::kNone && fault != Fault::kNoData) fault_active = true;
    const double reachable = stall_below >= 0 ? std::max(target, stall_below) : target;
    const double from = gap;
    const double f = sweep([&](double s) { return collides(hand, from + s * (reachable - from), nullptr); });
    gap = from + f * (reachable - from);
    r.ok = true;
    r.position = gap;
    r.stalled = std::abs(gap - target) > 1e-4;
    r.reached_goal = !r.stalled;
    r.effort = r.stalled ? effort : 0;
    call.to = gap;
    call.stalled = r.stalled;
    grips.push_back(call);
    queueSample();
    return r;
  }

  Eigen::Isometry3d handPose() override {
    Eigen::Isometry3d p = goal_;
    p.translation() = goal_ * hand;
    return p;
  }
  double gripperGap() override { return gap; }

  bool waitForSamples(double timeout, std::vector<PressureSample>* samples) override {
    EXPECT_GT(timeout, 0);
    ++waits;
    if (fault == Fault::kNoData) return false;
    const bool stopped = fault_active && fault == Fault::kStop;
    if (!stopped) queue_.push_back(makeSample());
    samples->insert(samples->end(), queue_.begin(), queue_.end());
    queue_.clear();
    return !stopped;
  }

  /// Newtons per cell from the current geometry.
  std::array<std::array<double, kCellsPerFinger>, 2> cellForces() const {
    std::array<std::array<double, kCellsPerFinger>, 2> forces{};
    constexpr double kTouch = 2e-4;  // m: boxes this close are in contact
    for (int fi = 0; fi < 2; ++fi) {
      const Finger finger = fi == 0 ? Finger::kLeft : Finger::kRight;
      const Box fb = fingerBox(finger, gap);
      const FingertipLayout& layout = FingertipLayout::get(finger);
      for (const Box& object : objects) {
        const Box b = object.shifted(-hand);
        Eigen::Vector3d d;
        for (int i = 0; i < 3; ++i) d[i] = std::max(b.min[i] - fb.max[i], fb.min[i] - b.max[i]);
        if (d.maxCoeff() > kTouch) continue;
        int k = 0;
        d.maxCoeff(&k);                                    // the axis along which they touch
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // outward normal of the touched finger face
        const bool above = b.min[k] >= fb.max[k] - kTouch;
        if (k == 0 && !above) continue;  // the fingertip's rear is not sensorised
        normal[k] = above ? 1.f : -1.f;
        Eigen::Vector3d lo, hi;  // the contact patch
        for (int i = 0; i < 3; ++i) {
          lo[i] = std::max(fb.min[i], b.min[i]);
          hi[i] = std::min(fb.max[i], b.max[i]);
        }
        const Eigen::Vector3d origin = fingertipOrigin(finger, gap);
        for (const Cell& cell : layout.cells()) {
          if (cell.normal.dot(normal) < 0.99f) continue;
          const Eigen::Vector3d centre = origin + cell.centre.cast<double>();
          bool under = true;
          for (int i = 0; i < 3; ++i) {
            if (i == k) continue;
            double half = 0.5 * cell.size.maxCoeff();
            if (cell.region == Region::kPad) half = 0.5 * (i == 0 ? cell.size.x() : cell.size.y());
            under &= std::min(hi[i], centre[i] + half) - std::max(lo[i], centre[i] - half) >= 5e-4;
          }
          if (under) forces[fi][cell.index] += 1.5;
        }
      }
    }
    return forces;
  }

 private:
  /// Largest free fraction of a motion parametrised by s in [0, 1] (1: free all the way).
  static double sweep(const std::function<bool(double)>& hits) {
    constexpr int kSteps = 2000;
    for (int i = 1; i <= kSteps; ++i) {
      const double s = static_cast<double>(i) / kSteps;
      if (!hits(s)) continue;
      double lo = static_cast<double>(i - 1) / kSteps, hi = s;
      for (int j = 0; j < 40; ++j) {
        const double mid = 0.5 * (lo + hi);
        (hits(mid) ? hi : lo) = mid;
      }
      return lo;
    }
    return 1.0;
  }

  bool collides(const Eigen::Vector3d& h, double g, std::string* link) const {
    for (const Box& object : objects) {
      const Box b = object.shifted(-h);
      const std::pair<const char*, Box> links[] = {{"l_finger_tip", fingerBox(Finger::kLeft, g)},
                                                   {"r_finger_tip", fingerBox(Finger::kRight, g)},
                                                   {"palm", kPalm}};
      for (const auto& [name, box] : links) {
        if (overlaps(box, b)) {
          if (link) *link = name;
          return true;
        }
      }
    }
    return false;
  }

  PressureSample makeSample() {
    t_ += 0.02;
    ++count_;
    PressureSample s;
    s.stamp = t_;
    const auto forces = cellForces();
    for (int f = 0; f < 2; ++f) {
      for (int i = 0; i < kCellsPerFinger; ++i) pressed_[f][i] |= forces[f][i] > 0;
    }
    for (int f = 0; f < 2; ++f) {
      std::vector<int16_t>& cells = f == 0 ? s.left : s.right;
      const FingertipLayout& layout = FingertipLayout::get(f == 0 ? Finger::kLeft : Finger::kRight);
      for (int i = 0; i < kCellsPerFinger; ++i) {
        const int ripple = static_cast<int>((count_ * 7 + i * 3) % 11) - 5;
        const double counts = 2000 + 37 * i + 500 * f + ripple + layout.toCounts(i, forces[f][i]);
        cells.push_back(static_cast<int16_t>(counts + (pressed_[f][i] && forces[f][i] == 0 ? creep : 0.0)));
      }
    }
    if (fault_active) {
      if (fault == Fault::kWrongCount) s.left.pop_back();
      if (fault == Fault::kAllZero) {
        std::fill(s.left.begin(), s.left.end(), 0);
        std::fill(s.right.begin(), s.right.end(), 0);
      }
      if (fault == Fault::kOldStamp) s.stamp = t_ - 1.0;
    }
    return s;
  }

  void queueSample() {
    if (fault == Fault::kNoData || (fault_active && fault == Fault::kStop)) return;
    queue_.push_back(makeSample());
  }

  Eigen::Isometry3d goal_;
  std::deque<PressureSample> queue_;
  std::array<std::array<bool, kCellsPerFinger>, 2> pressed_{};
  double t_ = 0;
  long count_ = 0;
};

ReactiveGoal makeGoal(const Eigen::Isometry3d& pose, bool side) {
  ReactiveGoal g;
  g.grasp_pose = pose;
  g.approach_distance = 0.1;
  g.gripper_opening = 0.08;
  g.max_contact_force = 20.0;
  g.side_grasp = side;
  return g;
}

/// Checks that hold for every scenario: the force limit and the hand's fixed orientation.
void expectWithinLimits(const FakeWorld& w, double max_force) {
  for (const auto& m : w.moves) {
    EXPECT_GT(m.force, 0);
    EXPECT_LE(m.force, max_force);
    EXPECT_GT(m.speed, 0);
  }
  for (const auto& g : w.grips) {
    EXPECT_GT(g.effort, 0);
    EXPECT_LE(g.effort, max_force);
  }
  EXPECT_EQ(w.rotation_changes, 0);
}

std::vector<double> values(const ReactiveResult& r, GraspEvent event, int grasp_attempt = -1) {
  std::vector<double> v;
  for (const auto& e : r.log) {
    if (e.event == event && (grasp_attempt < 0 || e.grasp_attempt == grasp_attempt)) v.push_back(e.value);
  }
  return v;
}

std::vector<std::string> details(const ReactiveResult& r, GraspEvent event) {
  std::vector<std::string> v;
  for (const auto& e : r.log) {
    if (e.event == event) v.push_back(e.detail);
  }
  return v;
}

std::string dump(const ReactiveResult& r) {
  return std::string(errorCodeName(r.error_code)) + ": " + r.error_message + "\n  " + r.logSummary();
}

Box box(double x0, double y0, double z0, double x1, double y1, double z1) { return {{x0, y0, z0}, {x1, y1, z1}}; }

/// An object 0.04 wide between the fingers, reaching past the fingertips.
const Box kCentredObject = box(0.15, -0.02, -0.05, 0.3, 0.02, 0.05);

struct GraspRun {
  ReactiveResult result;
  std::vector<ReactiveFeedback> feedback;
};

GraspRun runGrasp(FakeWorld& w, const ReactiveGoal& goal, const ReactiveParams& params = ReactiveParams()) {
  GraspRun run;
  ReactiveGrasp grasp(params);
  run.result = grasp.run(goal, w, w, [&](const ReactiveFeedback& f) { run.feedback.push_back(f); });
  expectWithinLimits(w, goal.max_contact_force);
  return run;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

TEST(ReactiveParams, DefaultsAreTheOriginalsAndValid) {
  const ReactiveParams p;
  EXPECT_EQ(p.validate(), "");
  EXPECT_DOUBLE_EQ(p.approach_step, 0.005);
  EXPECT_DOUBLE_EQ(p.back_off, 0.03);
  EXPECT_DOUBLE_EQ(p.side_step, 0.015);
  EXPECT_EQ(p.max_approach_tries, 5);
  EXPECT_DOUBLE_EQ(p.side_step_shrink, 0.5);
  EXPECT_DOUBLE_EQ(p.goal_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(p.close_step / p.close_step_period, 0.001 / 0.05);
  EXPECT_DOUBLE_EQ(p.adjust_forward, 0.02);
  EXPECT_DOUBLE_EQ(p.adjust_shift, 0.007);  // ours (the original's 0.015 overshoots a can's contact line)
  EXPECT_DOUBLE_EQ(p.adjust_shift_shrink, 0.5);
  EXPECT_EQ(p.max_adjust_tries, 3);
  EXPECT_DOUBLE_EQ(p.side_grasp_forward, 0.06);
  EXPECT_DOUBLE_EQ(p.top_grasp_forward, 0.03);
  EXPECT_EQ(p.grasp_tries, 2);
  EXPECT_DOUBLE_EQ(p.empty_gap, 0.0);
  EXPECT_DOUBLE_EQ(p.min_object_gap, 0.002);
  EXPECT_DOUBLE_EQ(p.max_gap, 0.09);
}

TEST(ReactiveParams, ValidateNamesTheBadValue) {
  const std::vector<std::pair<std::function<void(ReactiveParams&)>, std::string>> cases = {
      {[](ReactiveParams& p) { p.approach_step = 0; }, "approach_step"},
      {[](ReactiveParams& p) { p.approach_step = kNaN; }, "approach_step"},
      {[](ReactiveParams& p) { p.side_step = -0.01; }, "side_step"},
      {[](ReactiveParams& p) { p.max_approach_tries = -1; }, "max_approach_tries"},
      {[](ReactiveParams& p) { p.side_step_shrink = 1.5; }, "side_step_shrink"},
      {[](ReactiveParams& p) { p.max_approach_angle = 2.0; }, "max_approach_angle"},
      {[](ReactiveParams& p) { p.close_step = 0.1; }, "close_step"},
      {[](ReactiveParams& p) { p.close_step_period = 0; }, "close_step_period"},
      {[](ReactiveParams& p) { p.close_effort = -1; }, "close_effort"},
      {[](ReactiveParams& p) { p.max_close_stall_steps = 0; }, "max_close_stall_steps"},
      {[](ReactiveParams& p) { p.min_contact_row = 5; }, "min_contact_row"},
      {[](ReactiveParams& p) { p.adjust_shift_shrink = 0; }, "adjust_shift_shrink"},
      {[](ReactiveParams& p) { p.firm_close_effort = 0; }, "firm_close_effort"},
      {[](ReactiveParams& p) { p.grasp_tries = 0; }, "grasp_tries"},
      {[](ReactiveParams& p) { p.min_object_gap = 0.1; }, "max_gap"},
      {[](ReactiveParams& p) { p.sample_timeout = 0; }, "sample_timeout"},
      {[](ReactiveParams& p) { p.contact.pad_margin = 0; }, "margins"},
  };
  for (const auto& [mutate, name] : cases) {
    ReactiveParams p;
    mutate(p);
    EXPECT_NE(p.validate().find(name), std::string::npos)
        << "expected a complaint about " << name << ", got '" << p.validate() << "'";
  }
}

TEST(AssessContacts, ForwardWhenTheDeepestPadContactIsNearerTheTipThanMinRow) {
  FingerContact l, r;
  EXPECT_FALSE(assessContacts(l, r, 1).front());
  EXPECT_FALSE(assessContacts(l, r, 1).forward);
  EXPECT_FALSE(assessContacts(l, r, 1).centred());
  l.regions = 1u << static_cast<int>(Region::kPad);
  l.deepest_row = 0;
  l.columns = 0b010;
  EXPECT_TRUE(assessContacts(l, r, 1).forward) << "tip row only";
  EXPECT_FALSE(assessContacts(l, r, 0).forward) << "row 0 is deep enough when min_contact_row is 0";
  r = l;
  r.deepest_row = 1;
  EXPECT_FALSE(assessContacts(l, r, 1).forward) << "one finger's contact reaches min_contact_row";
  EXPECT_TRUE(assessContacts(l, r, 2).forward);
  EXPECT_TRUE(assessContacts(l, r, 1).centred());
  // A tip contact is not a pad contact.
  FingerContact tip_only;
  tip_only.regions = 1u << static_cast<int>(Region::kTip);
  EXPECT_FALSE(assessContacts(tip_only, tip_only, 1).front());
}

TEST(AssessContacts, ShiftSignFollowsEachPadsColumnsInG) {
  const auto pad = [](unsigned columns) {
    FingerContact c;
    if (columns) c.regions = 1u << static_cast<int>(Region::kPad);
    c.deepest_row = columns ? 3 : -1;
    c.columns = columns;
    return c;
  };
  const FingerContact none = pad(0);
  // Left column 0 and right column 2 lie on +Gz (the right pad mirrors z).
  EXPECT_EQ(assessContacts(pad(0b001), none, 1).shift, 1);
  EXPECT_EQ(assessContacts(pad(0b100), none, 1).shift, -1);
  EXPECT_EQ(assessContacts(none, pad(0b001), 1).shift, -1);
  EXPECT_EQ(assessContacts(none, pad(0b100), 1).shift, 1);
  EXPECT_EQ(assessContacts(pad(0b001), pad(0b100), 1).shift, 1) << "both on +Gz";
  EXPECT_EQ(assessContacts(pad(0b100), pad(0b001), 1).shift, -1) << "both on -Gz";
  EXPECT_EQ(assessContacts(pad(0b001), pad(0b001), 1).shift, 0) << "opposite sides of G";
  EXPECT_EQ(assessContacts(pad(0b101), none, 1).shift, 0);
  EXPECT_EQ(assessContacts(pad(0b011), none, 1).shift, 0) << "a centre column is centred enough";
  EXPECT_EQ(assessContacts(pad(0b001), pad(0b010), 1).shift, 0);
}

// ---------------------------------------------------------------------------------------------------------------

TEST(ReactiveGraspRun, StraightApproachSucceeds) {
  FakeWorld w(sidePose());
  w.objects = {kCentredObject};
  const ReactiveGoal goal = makeGoal(w.goal(), true);  // approach_direction zero: along Gx
  const GraspRun run = runGrasp(w, goal);
  const ReactiveResult& r = run.result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(r.error_code, ErrorCode::kSuccess);
  EXPECT_NEAR(r.gripper_opening, 0.04, 2e-4);
  EXPECT_LT(w.toGoal(r.final_pose.translation()).norm(), 1e-6);
  EXPECT_EQ(r.grasp_attempts, 1);
  EXPECT_EQ(r.count(GraspEvent::kGoalReached), 1);
  EXPECT_EQ(r.count(GraspEvent::kBackOff), 0);
  EXPECT_EQ(r.count(GraspEvent::kBothTouch), 1);
  EXPECT_EQ(r.count(GraspEvent::kContactsCentred), 1);
  EXPECT_EQ(r.count(GraspEvent::kFirmClose), 1);
  EXPECT_EQ(r.count(GraspEvent::kGoalMovedForward), 0);
  // The one-line log the server prints: every step in order, with its phase and value.
  const std::string summary = r.logSummary();
  EXPECT_EQ(summary.find("approach#0 pregrasp 0.1; approach#0 goal reached; close#0 "), 0u) << summary;
  EXPECT_NE(summary.find("; firm close#0 firm close 20; verdict#0 verdict "), std::string::npos) << summary;
  // Pregrasp 0.1 back along Gx, then guarded steps of at most 5 mm to the goal.
  ASSERT_FALSE(w.moves.empty());
  EXPECT_LT((w.moves[0].target - Eigen::Vector3d(-0.1, 0, 0)).norm(), 1e-9);
  int guarded = 0;
  for (size_t i = 1; i < w.moves.size(); ++i) {
    if (!w.moves[i].stop_on_contact) continue;
    ++guarded;
    EXPECT_LE((w.moves[i].target - w.moves[i].from).norm(), 0.005 + 1e-9);
  }
  EXPECT_EQ(guarded, 20);
  // Both pads report cells at the end, pad cells only.
  ASSERT_FALSE(r.l_touching_cells.empty());
  ASSERT_FALSE(r.r_touching_cells.empty());
  for (uint8_t c : r.l_touching_cells) EXPECT_GE(c, 7);
  for (uint8_t c : r.r_touching_cells) EXPECT_GE(c, 7);
  // The firm close squeezes with the goal's limit (20 N < the 50 N firm close).
  ASSERT_FALSE(w.grips.empty());
  EXPECT_DOUBLE_EQ(w.grips.back().target, 0.0);
  EXPECT_DOUBLE_EQ(w.grips.back().effort, 20.0);
  // Feedback runs through the phases in order.
  std::vector<Phase> phases;
  for (const auto& f : run.feedback) {
    if (phases.empty() || phases.back() != f.phase) phases.push_back(f.phase);
  }
  EXPECT_EQ(phases,
            (std::vector<Phase>{Phase::kApproach, Phase::kClose, Phase::kAdjust, Phase::kFirmClose, Phase::kVerdict}));
}

TEST(ReactiveGraspRun, OneFingerTouchBacksOffAndSideStepsTowardsIt) {
  FakeWorld w(sidePose());
  // Overlaps the left fingertip's path by 5 mm; one 15 mm step to the left clears both fingers.
  w.objects = {box(0.15, 0.005, -0.05, 0.3, 0.045, 0.05)};
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(details(r, GraspEvent::kFingerContact), std::vector<std::string>{"left"});
  EXPECT_EQ(values(r, GraspEvent::kSideStep), std::vector<double>{0.015});
  EXPECT_EQ(r.count(GraspEvent::kSideStepShrunk), 0);
  EXPECT_EQ(r.count(GraspEvent::kGoalReached), 1);
  // The back-off: one free move 0.03 m straight back along the approach.
  int back_offs = 0;
  for (const auto& m : w.moves) {
    if (!m.stop_on_contact && (m.to - m.from - Eigen::Vector3d(-0.03, 0, 0)).norm() < 1e-9) ++back_offs;
  }
  EXPECT_EQ(back_offs, 1);
  // Approached at Gy = 0.015, then the compliant close centred the hand on the object (Gy = 0.025).
  const Eigen::Vector3d end = w.toGoal(r.final_pose.translation());
  EXPECT_NEAR(end.x(), 0.0, 1e-6);
  EXPECT_NEAR(end.y(), 0.025, 2e-4);
  EXPECT_NEAR(end.z(), 0.0, 1e-9);
  EXPECT_NEAR(r.gripper_opening, 0.04, 2e-4);
}

TEST(ReactiveGraspRun, BothFingersTouchedShrinksTheSideStep) {
  FakeWorld w(sidePose());
  // 0.075 wide: left touches at Gy = 0, right after the step to 0.015; only 0.005..0.01 fits between the fingers.
  w.objects = {box(0.15, -0.03, -0.05, 0.3, 0.045, 0.05)};
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(details(r, GraspEvent::kFingerContact), (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(values(r, GraspEvent::kSideStepShrunk), std::vector<double>{0.0075});
  const std::vector<double> steps = values(r, GraspEvent::kSideStep);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_DOUBLE_EQ(steps[0], 0.015);
  EXPECT_DOUBLE_EQ(steps[1], -0.0075);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).y(), 0.0075, 2e-4);
  EXPECT_NEAR(r.gripper_opening, 0.075, 2e-4);
}

TEST(ReactiveGraspRun, PartOpenFingersLandingOnAWiderObjectOpenFullyAndReachTheGoal) {
  // The planner saw only a sliver of a 7.5 cm face and suggested 4 cm: both fingertips land on the face.
  FakeWorld w(sidePose());
  w.objects = {box(0.15, -0.0375, -0.05, 0.3, 0.0375, 0.05)};
  ReactiveGoal goal = makeGoal(w.goal(), true);
  goal.gripper_opening = 0.04;
  const ReactiveResult r = runGrasp(w, goal).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(details(r, GraspEvent::kFingerContact), std::vector<std::string>{"both"});
  EXPECT_EQ(values(r, GraspEvent::kWidened), std::vector<double>{0.09});
  EXPECT_EQ(r.count(GraspEvent::kSideStep), 0);
  EXPECT_EQ(r.count(GraspEvent::kGoalReached), 1);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).x(), 0.0, 1e-6);
  EXPECT_NEAR(r.gripper_opening, 0.075, 2e-4);
  // The fingers opened only after the back-off: the tips had met the face at G x = 0.15 - 0.186, 3 cm before.
  const auto widened = std::find_if(w.grips.begin(), w.grips.end(), [](const auto& g) { return g.target > 0.089; });
  ASSERT_NE(widened, w.grips.end());
  EXPECT_LT(widened->hand.x(), 0.15 - kTipX1 - 0.025);

  // Without the widening (the original), both fingertips on the face end the approach there and the close finds
  // nothing between the pads.
  FakeWorld w2(sidePose());
  w2.objects = w.objects;
  ReactiveParams original;
  original.widen_on_contact = false;
  const ReactiveResult r2 = runGrasp(w2, goal, original).result;
  EXPECT_EQ(r2.count(GraspEvent::kWidened), 0);
  EXPECT_GE(r2.count(GraspEvent::kBothFingersTouched), 1);
  EXPECT_FALSE(r2.success);
}

TEST(ReactiveGraspRun, ApproachTriesExhaustedClosesAnywayAndReportsTheTruth) {
  FakeWorld w(sidePose());
  // A wall to the left: the left fingertip hits it after every step towards it.
  w.objects = {box(0.15, 0.037, -0.05, 0.3, 1.0, 0.05)};
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ErrorCode::kObjectLost) << dump(r);
  EXPECT_EQ(values(r, GraspEvent::kSideStep, 0), std::vector<double>(5, 0.015));
  EXPECT_EQ(values(r, GraspEvent::kApproachTriesExhausted, 0).size(), 1u);
  EXPECT_EQ(values(r, GraspEvent::kClosedEmpty, 0).size(), 1u);
  EXPECT_EQ(r.grasp_attempts, 2);
  EXPECT_NEAR(r.gripper_opening, 0.0, 1e-6);
  EXPECT_NE(r.error_message.find("nothing between"), std::string::npos);
}

TEST(ReactiveGraspRun, ContactWithinGoalToleranceCountsAsArrived) {
  FakeWorld w(sidePose());
  // Something in front of the left fingertip 5 mm before the goal.
  w.objects = {kCentredObject, box(0.181, 0.045, -0.05, 0.2, 0.06, 0.05)};
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  ASSERT_TRUE(r.success) << dump(r);
  const std::vector<double> within = values(r, GraspEvent::kWithinGoalTolerance);
  ASSERT_EQ(within.size(), 1u);
  EXPECT_NEAR(within[0], 0.005, 1e-4);
  EXPECT_EQ(r.count(GraspEvent::kBackOff), 0);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).x(), -0.005, 1e-4);
}

TEST(ReactiveGraspRun, PalmContactEndsTheApproachAndCloses) {
  FakeWorld w(sidePose());
  w.objects = {box(0.12, -0.02, -0.05, 0.3, 0.02, 0.05)};  // the palm front meets it 18 mm before the goal
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  ASSERT_TRUE(r.success) << dump(r);
  ASSERT_EQ(details(r, GraspEvent::kObstacleStop).size(), 1u);
  EXPECT_NE(details(r, GraspEvent::kObstacleStop)[0].find("palm"), std::string::npos);
  EXPECT_EQ(r.count(GraspEvent::kBackOff), 0);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).x(), -0.018, 1e-4);
}

TEST(ReactiveGraspClose, LeftTouchesFirstAndStaysPut) {
  FakeWorld w(sidePose());
  w.hand = Eigen::Vector3d::Zero();
  w.gap = 0.08;
  w.objects = {box(0.15, -0.005, -0.05, 0.3, 0.035, 0.05)};  // 5 mm from the left pad, 35 mm from the right
  ReactiveGrasp grasp;
  const ReactiveResult r = grasp.compliantClose(20.0, w, w);
  expectWithinLimits(w, 20.0);
  ASSERT_TRUE(r.success) << dump(r);
  ASSERT_EQ(details(r, GraspEvent::kFirstTouch), std::vector<std::string>{"left"});
  EXPECT_NEAR(values(r, GraspEvent::kFirstTouch)[0], 0.07, 2e-4);
  EXPECT_EQ(r.count(GraspEvent::kBothTouch), 1);
  EXPECT_EQ(r.count(GraspEvent::kFirmClose), 0);
  EXPECT_NEAR(r.gripper_opening, 0.04, 2e-4);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).y(), 0.015, 2e-4);  // moved towards the left finger
  // After the first touch the left pad stays at the object's face while the right one comes in.
  int after_touch = 0;
  for (const auto& g : w.grips) {
    if (g.to > 0.07 - 1e-4) continue;
    ++after_touch;
    EXPECT_NEAR(FakeWorld::padFace(Finger::kLeft, g.hand, g.to), 0.035, 1e-4);
  }
  EXPECT_GE(after_touch, 29);
  // Each step closes 1 mm at most, paced at 0.05 s of sample time per step.
  for (size_t i = 0; i < w.grips.size(); ++i) {
    EXPECT_LE(w.grips[i].from - w.grips[i].target, 0.001 + 1e-12);
    if (i > 0) {
      EXPECT_GE(w.grips[i].stamp - w.grips[i - 1].stamp, 0.05 - 1e-9);
    }
  }
}

TEST(ReactiveGraspClose, RightTouchesFirstInARotatedFrame) {
  FakeWorld w(topPose());
  w.hand = Eigen::Vector3d::Zero();
  w.gap = 0.08;
  w.objects = {box(0.15, -0.035, -0.05, 0.3, 0.005, 0.05)};  // 5 mm from the right pad
  const Eigen::Vector3d start = w.handPose().translation();
  ReactiveGrasp grasp;
  const ReactiveResult r = grasp.compliantClose(20.0, w, w);
  expectWithinLimits(w, 20.0);
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(details(r, GraspEvent::kFirstTouch), std::vector<std::string>{"right"});
  // Moved 15 mm along -Gy, which is +Wx for this pose.
  EXPECT_LT((r.final_pose.translation() - start - Eigen::Vector3d(0.015, 0, 0)).norm(), 2e-4);
  for (const auto& g : w.grips) {
    if (g.to <= 0.07 - 1e-4) {
      EXPECT_NEAR(FakeWorld::padFace(Finger::kRight, g.hand, g.to), -0.035, 1e-4);
    }
  }
}

TEST(ReactiveGraspAdjust, TooShallowMovesForwardAlongGx) {
  FakeWorld w(sidePose());
  w.objects = {box(0.178, -0.02, -0.05, 0.3, 0.02, 0.05)};  // only the tip-most pad row reaches it at the goal
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(values(r, GraspEvent::kAdjustForward), std::vector<double>{0.02});
  EXPECT_EQ(r.count(GraspEvent::kAdjustShift), 0);
  EXPECT_EQ(r.count(GraspEvent::kContactsCentred), 1);
  EXPECT_EQ(r.grasp_attempts, 1);
  EXPECT_LT((w.toGoal(r.final_pose.translation()) - Eigen::Vector3d(0.02, 0, 0)).norm(), 1e-6);
  // Deeper than the tip row now.
  bool deep = false;
  for (uint8_t c : r.l_touching_cells) deep |= c >= FingertipLayout::padCell(1, 0);
  EXPECT_TRUE(deep);
}

TEST(ReactiveGraspAdjust, OneOuterColumnShiftsAlongGz) {
  for (const double sign : {1.0, -1.0}) {
    SCOPED_TRACE(sign > 0 ? "object on +Gz" : "object on -Gz");
    FakeWorld w(topPose());
    // Covers only the outer pad column on one side of G (left column 0 and right column 2 for +Gz).
    w.objects = {sign > 0 ? box(0.15, -0.02, 0.003, 0.3, 0.02, 0.05) : box(0.15, -0.02, -0.05, 0.3, 0.02, -0.003)};
    const ReactiveGoal goal = makeGoal(w.goal(), false);
    const ReactiveResult r = runGrasp(w, goal).result;
    ASSERT_TRUE(r.success) << dump(r);
    EXPECT_EQ(values(r, GraspEvent::kAdjustShift), std::vector<double>{sign * 0.007});
    EXPECT_EQ(r.count(GraspEvent::kAdjustForward), 0);
    // Gz is +Wy for this pose.
    EXPECT_LT((r.final_pose.translation() - goal.grasp_pose.translation() - Eigen::Vector3d(0, sign * 0.007, 0)).norm(),
              1e-6);
  }
}

TEST(ReactiveGraspAdjust, ContactFlippingSidesHalvesTheShift) {
  FakeWorld w(sidePose());
  // A plate 5 mm thick in z, on the +Gz outer column: the first shift carries it onto the -Gz one, the halved
  // shift back brings it onto the centre column.
  w.objects = {box(0.15, -0.02, 0.003, 0.3, 0.02, 0.008)};
  ReactiveParams p;
  p.adjust_shift = 0.015;  // the original's shift, which overshoots the plate
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true), p).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(values(r, GraspEvent::kAdjustShift), (std::vector<double>{0.015, -0.0075}));
  EXPECT_EQ(r.count(GraspEvent::kContactsCentred), 1);
  EXPECT_EQ(r.count(GraspEvent::kGoalMovedForward), 0);
  EXPECT_EQ(r.grasp_attempts, 1);
  EXPECT_NEAR(w.toGoal(r.final_pose.translation()).z(), 0.0075, 1e-6);
  EXPECT_EQ(r.error_message.find("off-centre"), std::string::npos) << r.error_message;
}

TEST(ReactiveGraspAdjust, OffCentreAfterTheTriesKeepsTheGraspWithoutMovingForward) {
  FakeWorld w(sidePose());
  // The original's fixed 15 mm shift (shrink 1): whichever way the hand shifts, only one outer column touches the
  // plate, so the adjustments oscillate until they run out. Moving along the approach cannot fix an offset across
  // it, so the firm close stands.
  w.objects = {box(0.15, -0.02, 0.003, 0.3, 0.02, 0.008)};
  ReactiveParams p;
  p.adjust_shift = 0.015;
  p.adjust_shift_shrink = 1.0;
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true), p).result;
  EXPECT_EQ(r.grasp_attempts, 1) << dump(r);
  EXPECT_EQ(values(r, GraspEvent::kAdjustShift), (std::vector<double>{0.015, -0.015, 0.015}));
  EXPECT_EQ(r.count(GraspEvent::kAdjustTriesExhausted), 1);
  EXPECT_EQ(r.count(GraspEvent::kFirmClose), 1);
  EXPECT_EQ(r.count(GraspEvent::kGoalMovedForward), 0);
  // Both pads hold it, so it is a grasp, but the result says the contacts are off-centre.
  EXPECT_TRUE(r.success);
  EXPECT_NE(r.error_message.find("off-centre"), std::string::npos) << r.error_message;
}

TEST(ReactiveGraspAdjust, TipContactAfterTheTriesMovesTheGoalForwardAndRetriesOnce) {
  FakeWorld w(sidePose());
  w.objects = {box(0.178, -0.02, -0.05, 0.3, 0.02, 0.05)};  // only the tip-most pad row reaches it at the goal
  ReactiveParams p;
  p.adjust_forward = 0.0;  // the adjustments cannot go deeper, so only the retry can
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true), p).result;
  ASSERT_TRUE(r.success) << dump(r);
  EXPECT_EQ(r.grasp_attempts, 2);
  EXPECT_EQ(values(r, GraspEvent::kAdjustTriesExhausted, 0).size(), 1u);
  EXPECT_EQ(values(r, GraspEvent::kGoalMovedForward), std::vector<double>{0.06});
  EXPECT_EQ(values(r, GraspEvent::kContactsCentred, 1).size(), 1u);
  EXPECT_GT(w.toGoal(r.final_pose.translation()).x(), 0.02) << "the retry grasped deeper";
}

TEST(ReactiveGraspAdjust, NothingAtTheGoalMovesTheGoalForward) {
  for (const bool side : {true, false}) {
    SCOPED_TRACE(side ? "side grasp" : "top grasp");
    FakeWorld w(side ? sidePose() : topPose());
    w.objects = {box(0.19, -0.02, -0.05, 0.3, 0.02, 0.05)};  // just beyond the fingertips at the goal
    const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), side)).result;
    ASSERT_TRUE(r.success) << dump(r);
    EXPECT_EQ(r.grasp_attempts, 2);
    EXPECT_EQ(values(r, GraspEvent::kClosedEmpty, 0).size(), 1u);
    EXPECT_EQ(values(r, GraspEvent::kGapTooSmall, 0).size(), 1u);
    EXPECT_EQ(values(r, GraspEvent::kGoalMovedForward), std::vector<double>{side ? 0.06 : 0.03});
    EXPECT_EQ(values(r, GraspEvent::kBackOff, 0), std::vector<double>{0.03}) << "backed off before re-zeroing";
    // Side: the palm meets the object 8 mm short of the new goal (within tolerance); top: at the new goal.
    EXPECT_NEAR(w.toGoal(r.final_pose.translation()).x(), side ? 0.052 : 0.03, 1e-4);
    EXPECT_NEAR(r.gripper_opening, 0.04, 2e-4);
  }
}

TEST(ReactiveGraspVerdict, NothingBetweenTheFingersIsObjectLost) {
  FakeWorld w(sidePose());
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ErrorCode::kObjectLost);
  EXPECT_NEAR(r.gripper_opening, 0.0, 1e-9);
  EXPECT_EQ(r.grasp_attempts, 2);
  EXPECT_EQ(r.count(GraspEvent::kClosedEmpty), 2);
  EXPECT_EQ(r.count(GraspEvent::kFirmClose), 0);
  EXPECT_TRUE(r.l_touching_cells.empty());
  EXPECT_TRUE(r.r_touching_cells.empty());
  // The second approach ended 0.06 m along the approach from where the first one closed.
  EXPECT_LT((w.toGoal(r.final_pose.translation()) - Eigen::Vector3d(0.06, 0, 0)).norm(), 1e-6);
}

TEST(ReactiveGraspVerdict, GapHeldOpenWithoutPadContactIsNoSuccess) {
  FakeWorld w(sidePose());
  w.stall_below = 0.03;  // something between the fingers that no pad cell feels
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ErrorCode::kObjectLost);
  EXPECT_NEAR(r.gripper_opening, 0.03, 1e-6);
  EXPECT_EQ(r.count(GraspEvent::kCloseStalled), 2);
  EXPECT_EQ(r.count(GraspEvent::kNoPadContact), 2);
  EXPECT_EQ(r.count(GraspEvent::kFirmClose), 2);
  EXPECT_NE(r.error_message.find("no pad touches"), std::string::npos) << r.error_message;
  // Each close gives up after max_close_stall_steps (3) steps without progress; each firm close adds one more.
  int idle = 0;
  for (const auto& g : w.grips) idle += g.target < g.from - 1e-9 && g.to > g.from - 1e-6;
  EXPECT_EQ(idle, 2 * (3 + 1));
}

// ---------------------------------------------------------------------------------------------------------------

TEST(ReactiveGraspErrors, NoPressureDataBeforeAnythingMoves) {
  FakeWorld w(sidePose());
  w.fault = FakeWorld::Fault::kNoData;
  const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ErrorCode::kNoPressureData) << r.error_message;
  EXPECT_TRUE(w.moves.empty());
  EXPECT_TRUE(w.grips.empty());
}

TEST(ReactiveGraspErrors, SensorFaultsMidGrasp) {
  const std::pair<FakeWorld::Fault, ErrorCode> cases[] = {
      {FakeWorld::Fault::kStop, ErrorCode::kStalePressureData},
      {FakeWorld::Fault::kWrongCount, ErrorCode::kBadPressureData},
      {FakeWorld::Fault::kAllZero, ErrorCode::kBadPressureData},
      {FakeWorld::Fault::kOldStamp, ErrorCode::kBadPressureData},
  };
  for (const auto& [fault, code] : cases) {
    SCOPED_TRACE(errorCodeName(code));
    FakeWorld w(sidePose());
    w.objects = {kCentredObject};
    w.fault = fault;  // from the first closing command on
    const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.error_code, code) << r.error_message;
    EXPECT_NE(r.error_message.find("during close"), std::string::npos) << r.error_message;
    EXPECT_TRUE(w.fault_active);
    // Nothing more is commanded once the data is bad: the close stops after its first step.
    int closing = 0;
    for (const auto& g : w.grips) closing += g.target < g.from - 1e-9;
    EXPECT_EQ(closing, 1);
  }
}

TEST(ReactiveGraspErrors, MotionFailures) {
  {
    SCOPED_TRACE("hand motion fails during the approach");
    FakeWorld w(sidePose());
    w.objects = {kCentredObject};
    w.fail_move_at = 2;  // 0 pregrasp, 1 and 2 the first guarded steps
    const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
    EXPECT_EQ(r.error_code, ErrorCode::kMotionFailed);
    EXPECT_NE(r.error_message.find("during approach"), std::string::npos) << r.error_message;
    EXPECT_NE(r.error_message.find("scripted controller error"), std::string::npos) << r.error_message;
    EXPECT_EQ(w.moves.size(), 3u);
  }
  {
    SCOPED_TRACE("pregrasp blocked");
    FakeWorld w(sidePose());
    w.block_move_at = 0;
    const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
    EXPECT_EQ(r.error_code, ErrorCode::kMotionFailed);
    EXPECT_NE(r.error_message.find("pregrasp"), std::string::npos) << r.error_message;
    EXPECT_TRUE(w.grips.empty());
  }
  {
    SCOPED_TRACE("gripper fails");
    FakeWorld w(sidePose());
    w.fail_gripper_at = 0;
    const ReactiveResult r = runGrasp(w, makeGoal(w.goal(), true)).result;
    EXPECT_EQ(r.error_code, ErrorCode::kMotionFailed);
    EXPECT_NE(r.error_message.find("gripper"), std::string::npos) << r.error_message;
    EXPECT_EQ(w.moves.size(), 1u);
  }
}

TEST(ReactiveGraspErrors, PreemptStopsBeforeTheNextCommand) {
  FakeWorld w(sidePose());
  w.objects = {kCentredObject};
  Phase phase = Phase::kApproach;
  size_t moves_at_preempt = 0, grips_at_preempt = 0;
  bool preempted = false;
  ReactiveGrasp grasp;
  const ReactiveGoal goal = makeGoal(w.goal(), true);
  const ReactiveResult r = grasp.run(
      goal, w, w, [&](const ReactiveFeedback& f) { phase = f.phase; },
      [&]() {
        if (phase == Phase::kClose && !preempted) {
          preempted = true;
          moves_at_preempt = w.moves.size();
          grips_at_preempt = w.grips.size();
        }
        return preempted;
      });
  expectWithinLimits(w, goal.max_contact_force);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ErrorCode::kPreempted);
  EXPECT_NE(r.error_message.find("during close"), std::string::npos) << r.error_message;
  ASSERT_TRUE(preempted);
  EXPECT_EQ(w.moves.size(), moves_at_preempt);
  EXPECT_EQ(w.grips.size(), grips_at_preempt);
  for (const auto& g : w.grips) EXPECT_GE(g.target, 0.08 - 1e-12) << "closed after the preempt";
}

TEST(ReactiveGraspErrors, InvalidGoalsAreRejectedBeforeAnything) {
  const std::vector<std::pair<std::function<void(ReactiveGoal&)>, std::string>> cases = {
      {[](ReactiveGoal& g) { g.grasp_pose.translation().x() = kNaN; }, "not finite"},
      {[](ReactiveGoal& g) { g.grasp_pose.linear()(1, 2) = kNaN; }, "not finite"},
      {[](ReactiveGoal& g) { g.grasp_pose.linear() *= 1.1; }, "rotation"},
      {[](ReactiveGoal& g) { g.grasp_pose.linear().col(2) *= -1; }, "rotation"},
      {[](ReactiveGoal& g) { g.approach_direction = Eigen::Vector3d(kNaN, 0, 0); }, "approach direction"},
      {[](ReactiveGoal& g) { g.approach_direction = Eigen::Vector3d(1e-9, 0, 0); }, "approach direction"},
      {[](ReactiveGoal& g) { g.approach_direction = -Eigen::Vector3d::UnitX(); }, "deg off"},
      {[](ReactiveGoal& g) { g.approach_direction = Eigen::Vector3d::UnitY(); }, "deg off"},
      {[](ReactiveGoal& g) { g.approach_distance = 0; }, "approach_distance"},
      {[](ReactiveGoal& g) { g.approach_distance = -0.1; }, "approach_distance"},
      {[](ReactiveGoal& g) { g.approach_distance = kNaN; }, "approach_distance"},
      {[](ReactiveGoal& g) { g.gripper_opening = 0; }, "gripper_opening"},
      {[](ReactiveGoal& g) { g.gripper_opening = 0.002; }, "gripper_opening"},
      {[](ReactiveGoal& g) { g.gripper_opening = -0.01; }, "gripper_opening"},
      {[](ReactiveGoal& g) { g.gripper_opening = 0.0905; }, "gripper_opening"},
      {[](ReactiveGoal& g) { g.gripper_opening = kNaN; }, "gripper_opening"},
      {[](ReactiveGoal& g) { g.max_contact_force = 0; }, "max_contact_force"},
      {[](ReactiveGoal& g) { g.max_contact_force = -1; }, "max_contact_force"},
      {[](ReactiveGoal& g) { g.max_contact_force = kNaN; }, "max_contact_force"},
      {[](ReactiveGoal& g) { g.max_contact_force = std::numeric_limits<double>::infinity(); }, "max_contact_force"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    FakeWorld w(sidePose());
    ReactiveGoal goal = makeGoal(w.goal(), true);
    cases[i].first(goal);
    ReactiveGrasp grasp;
    const ReactiveResult r = grasp.run(goal, w, w);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.error_code, ErrorCode::kInvalidGoal);
    EXPECT_NE(r.error_message.find(cases[i].second), std::string::npos) << r.error_message;
    EXPECT_TRUE(w.moves.empty());
    EXPECT_TRUE(w.grips.empty());
    EXPECT_EQ(w.waits, 0);
  }
  // The edges of the valid ranges, and a non-unit direction (normalised).
  ReactiveGrasp grasp;
  ReactiveGoal goal = makeGoal(sidePose(), true);
  goal.gripper_opening = 0.09;
  goal.approach_direction = Eigen::Vector3d(2, 0, 2);  // 45 deg off Gx
  EXPECT_EQ(grasp.validateGoal(goal), "");
  goal.approach_direction = Eigen::Vector3d(1, 0, 1.8);  // 61 deg
  EXPECT_NE(grasp.validateGoal(goal), "");
}

TEST(ReactiveGraspErrors, InvalidParametersAreRejected) {
  ReactiveParams p;
  p.side_step = 0;
  ReactiveGrasp grasp(p);
  FakeWorld w(sidePose());
  const ReactiveGoal goal = makeGoal(w.goal(), true);
  ReactiveResult r = grasp.run(goal, w, w);
  EXPECT_EQ(r.error_code, ErrorCode::kInvalidGoal);
  EXPECT_EQ(r.error_message.rfind("invalid parameters: side_step", 0), 0u) << r.error_message;
  r = grasp.compliantClose(10.0, w, w);
  EXPECT_EQ(r.error_code, ErrorCode::kInvalidGoal);
  AdjustGoal adjust;
  adjust.max_contact_force = 10.0;
  r = grasp.adjustGrasp(adjust, w, w);
  EXPECT_EQ(r.error_code, ErrorCode::kInvalidGoal);
  EXPECT_TRUE(w.moves.empty());
  EXPECT_TRUE(w.grips.empty());
  EXPECT_EQ(w.waits, 0);
}

TEST(ReactiveGraspErrors, FingersNeverSqueezeHarderThanMaxContactForce) {
  for (const double limit : {5.0, 80.0}) {
    SCOPED_TRACE(limit);
    FakeWorld w(sidePose());
    w.objects = {box(0.15, 0.005, -0.05, 0.3, 0.045, 0.05)};  // side step, compliant close with hand motion
    ReactiveGoal goal = makeGoal(w.goal(), true);
    goal.max_contact_force = limit;
    const ReactiveResult r = runGrasp(w, goal).result;  // checks every command against the limit
    ASSERT_TRUE(r.success) << dump(r);
    // Below the 50 N defaults the limit is what is used; above it the defaults are.
    EXPECT_DOUBLE_EQ(w.grips.back().effort, std::min(limit, 50.0));
    for (const auto& m : w.moves) EXPECT_DOUBLE_EQ(m.force, limit);
  }
}

TEST(ReactiveGraspStandalone, AdjustGraspAfterCompliantCloseAndWithoutBaseline) {
  const Box shallow = box(0.178, -0.02, -0.05, 0.3, 0.02, 0.05);
  AdjustGoal adjust;
  adjust.max_contact_force = 20.0;
  adjust.gripper_opening = 0.08;
  {
    SCOPED_TRACE("after compliantClose");
    FakeWorld w(sidePose());
    w.hand = Eigen::Vector3d::Zero();
    w.gap = 0.08;
    w.objects = {shallow};
    ReactiveGrasp grasp;
    const ReactiveResult closed = grasp.compliantClose(20.0, w, w);
    ASSERT_TRUE(closed.success) << dump(closed);
    const size_t waits = w.waits;
    const ReactiveResult r = grasp.adjustGrasp(adjust, w, w);
    expectWithinLimits(w, 20.0);
    ASSERT_TRUE(r.success) << dump(r);
    EXPECT_EQ(values(r, GraspEvent::kAdjustForward), std::vector<double>{0.02});
    EXPECT_LT((w.toGoal(r.final_pose.translation()) - Eigen::Vector3d(0.02, 0, 0)).norm(), 1e-6);
    EXPECT_GT(static_cast<size_t>(w.waits), waits);
  }
  {
    SCOPED_TRACE("no baseline yet");
    FakeWorld w(sidePose());
    w.hand = Eigen::Vector3d::Zero();
    w.gap = 0.04;  // closed on the object already: must open to zero the pads
    w.objects = {shallow};
    ReactiveGrasp grasp;
    const ReactiveResult r = grasp.adjustGrasp(adjust, w, w);
    expectWithinLimits(w, 20.0);
    ASSERT_TRUE(r.success) << dump(r);
    ASSERT_FALSE(w.grips.empty());
    EXPECT_DOUBLE_EQ(w.grips.front().target, 0.08);
    EXPECT_EQ(values(r, GraspEvent::kAdjustForward), std::vector<double>{0.02});
  }
}
