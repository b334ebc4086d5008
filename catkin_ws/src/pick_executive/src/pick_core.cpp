#include "pick_executive/pick_core.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pick_executive {

namespace {
constexpr size_t kFirstPadCell = 7;  // PressureState: cells 7-21 are the pad
constexpr size_t kCells = 22;

/// Horizontal unit vector from the robot to the centre.
Eigen::Vector3d towardsCentre(const Workspace& ws) {
  const Eigen::Vector2d d = (ws.centre - ws.robot).normalized();
  return Eigen::Vector3d(d.x(), d.y(), 0.0);
}
}  // namespace

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kMoveToPregrasp:
      return "MOVE_TO_PREGRASP";
    case Phase::kSense:
      return "SENSE";
    case Phase::kGlobalSearch:
      return "GLOBAL_SEARCH";
    case Phase::kMoveToNewPregrasp:
      return "MOVE_TO_NEW_PREGRASP";
    case Phase::kLocalSearch:
      return "LOCAL_SEARCH";
    case Phase::kGrasp:
      return "GRASP";
    case Phase::kLift:
      return "LIFT";
    case Phase::kVerdict:
      return "VERDICT";
  }
  return "UNKNOWN";
}

std::string Workspace::validate() const {
  const double values[] = {table_height,     centre.x(),    centre.y(),     robot.x(),    robot.y(),
                           fingertip_offset, top_clearance, side_clearance, side_standoff};
  for (double v : values) {
    if (!std::isfinite(v)) return "workspace: non-finite value";
  }
  if ((centre - robot).norm() < 1e-3) return "workspace: robot and centre coincide (no side approach direction)";
  if (fingertip_offset <= 0 || top_clearance <= 0 || side_clearance <= 0 || side_standoff < 0)
    return "workspace: fingertip_offset, top_clearance and side_clearance must be > 0, side_standoff >= 0";
  return "";
}

Eigen::Isometry3d poseFrom(const Eigen::Vector3d& origin, const Eigen::Vector3d& gx, const Eigen::Vector3d& gy) {
  Eigen::Matrix3d r;
  r.col(0) = gx.normalized();
  r.col(1) = gy.normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = origin;
  return pose;
}

Eigen::Isometry3d topPregrasp(const Workspace& ws) {
  const Eigen::Vector3d gx(0, 0, -1);
  const Eigen::Vector3d gy = Eigen::Vector3d::UnitZ().cross(towardsCentre(ws));
  // The fingertips sit fingertip_offset ahead of G along Gx (down), so G is that much higher.
  const Eigen::Vector3d tips(ws.centre.x(), ws.centre.y(), ws.table_height + ws.top_clearance);
  return poseFrom(tips - ws.fingertip_offset * gx, gx, gy);
}

Eigen::Isometry3d sidePregrasp(const Workspace& ws) {
  const Eigen::Vector3d gx = towardsCentre(ws);
  const Eigen::Vector3d gy = Eigen::Vector3d::UnitZ().cross(gx);
  const Eigen::Vector3d tips =
      Eigen::Vector3d(ws.centre.x(), ws.centre.y(), ws.table_height + ws.side_clearance) - ws.side_standoff * gx;
  return poseFrom(tips - ws.fingertip_offset * gx, gx, gy);
}

Eigen::Isometry3d backOff(const Eigen::Isometry3d& grasp, double distance) {
  Eigen::Isometry3d out = grasp;
  out.translation() -= distance * grasp.linear().col(0);
  return out;
}

bool isTopGrasp(const Eigen::Isometry3d& grasp) { return -grasp.linear().col(0).z() > std::cos(M_PI / 4); }

bool closeTo(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double position, double angle) {
  return (a.translation() - b.translation()).norm() <= position &&
         Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() <= angle;
}

std::vector<Eigen::Isometry3d> viewArc(const Eigen::Isometry3d& pregrasp, const Eigen::Vector3d& target,
                                       const Eigen::Vector2d& robot, int count, double arc) {
  if (count < 2 || !(std::abs(arc) > 0)) return {pregrasp};
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  if (isTopGrasp(pregrasp)) {
    Eigen::Vector3d towards(target.x() - robot.x(), target.y() - robot.y(), 0);
    if (towards.norm() < 1e-6) towards = Eigen::Vector3d::UnitX();
    axis = Eigen::Vector3d::UnitZ().cross(towards).normalized();
  }
  std::vector<double> angles;
  for (int k = 0; k < count; ++k) angles.push_back(-arc / 2 + arc * k / (count - 1));
  // The angle nearest 0 last (ties: the later one), the others in order.
  const auto last =
      std::min_element(angles.rbegin(), angles.rend(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  std::rotate(last.base() - 1, last.base(), angles.end());
  std::vector<Eigen::Isometry3d> views;
  for (double a : angles) {
    const Eigen::Isometry3d swing =
        Eigen::Translation3d(target) * Eigen::AngleAxisd(a, axis) * Eigen::Translation3d(-target);
    views.push_back(swing * pregrasp);
  }
  return views;
}

std::string validatePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation, double tolerance) {
  if (!position.allFinite()) return "position is not finite";
  if (!orientation.coeffs().allFinite()) return "orientation is not finite";
  const double norm = orientation.norm();
  if (std::abs(norm - 1.0) > tolerance) {
    std::ostringstream s;
    s << "orientation quaternion has norm " << norm << " (must be 1 within " << tolerance << ")";
    return s.str();
  }
  return "";
}

bool padTouched(const std::vector<int16_t>& baseline, const std::vector<int16_t>& reading, int margin) {
  const size_t n = std::min({baseline.size(), reading.size(), kCells});
  for (size_t i = kFirstPadCell; i < n; ++i) {
    if (static_cast<int>(reading[i]) - static_cast<int>(baseline[i]) > margin) return true;
  }
  return false;
}

HoldVerdict judgeHold(const HoldEvidence& evidence, const HoldParams& params) {
  HoldVerdict v;
  std::ostringstream s;
  s.precision(4);
  if (!(evidence.gap > params.empty_gap + params.min_object_gap)) {
    s << "gripper closed to " << evidence.gap << " m (empty " << params.empty_gap << " m + " << params.min_object_gap
      << " m): nothing between the fingers";
    v.reason = s.str();
    return v;
  }
  if (params.require_pads) {
    if (!evidence.pads_known) {
      v.reason = "no pressure data to check the pads";
      return v;
    }
    if (!evidence.left_pad || !evidence.right_pad) {
      s << "gap " << evidence.gap << " m but the " << (evidence.left_pad ? "right" : "left")
        << " pad no longer touches";
      v.reason = s.str();
      return v;
    }
  }
  v.held = true;
  s << "held: gap " << evidence.gap << " m" << (params.require_pads ? ", both pads touching" : "");
  v.reason = s.str();
  return v;
}

std::vector<int16_t> baselineOf(const std::vector<std::vector<int16_t>>& samples) {
  if (samples.empty()) return {};
  std::vector<int16_t> out = samples.front();
  for (const auto& s : samples) {
    if (s.size() != out.size()) continue;
    for (size_t i = 0; i < s.size(); ++i) out[i] = std::max(out[i], s[i]);
  }
  return out;
}

Eigen::Vector2d binReleasePoint(const Eigen::Vector2d& centre, double spread, int n) {
  // Corners first: the four points farthest apart, so the first four objects land well clear of each other.
  static constexpr int kCells[9][2] = {{-1, -1}, {1, 1}, {-1, 1}, {1, -1}, {0, -1}, {0, 1}, {-1, 0}, {1, 0}, {0, 0}};
  const int* cell = kCells[((n % 9) + 9) % 9];
  return centre + spread * Eigen::Vector2d(cell[0], cell[1]);
}

}  // namespace pick_executive
