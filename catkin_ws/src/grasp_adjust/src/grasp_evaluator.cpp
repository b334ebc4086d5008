#include "grasp_adjust/grasp_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grasp_adjust {

PoseFrame::PoseFrame(const Eigen::Isometry3d& intended, const Eigen::Vector3d& pivot_g)
    : intended_(intended), pivot_g_(pivot_g), pivot_w_(intended * pivot_g) {}

Eigen::Isometry3d PoseFrame::pose(const PoseOffset& s) const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * intended_.linear();
  out.translation() = pivot_w_ + s.translation - out.linear() * pivot_g_;
  return out;
}

/// Per-point sums of one evaluation.
struct GraspEvaluator::Accumulator {
  unsigned target = 0;
  unsigned space = 0;
  unsigned collision = 0;
  std::array<unsigned, 4> quadrant{};
  double normals = 0;
  Eigen::Vector3d space_sum = Eigen::Vector3d::Zero();
  float max_abs_y = 0;
};

namespace {

/// Boxes unpacked for the inner loop.
struct BoxSet {
  Box palm, left, right, space, target, bounds;
  Eigen::Vector3f space_centre;
  explicit BoxSet(const GripperModel& m)
      : palm(m.box(BoxId::kPalm)),
        left(m.box(BoxId::kLeftFinger)),
        right(m.box(BoxId::kRightFinger)),
        space(m.box(BoxId::kSpace)),
        target(m.box(BoxId::kTarget)),
        bounds(m.bounds()),
        space_centre(m.box(BoxId::kSpace).centre()) {}
};

/// gripper_from_world as float rotation + the world position of G, shared by both evaluators.
struct FloatPose {
  Eigen::Matrix3f rt;  // R^T
  Eigen::Vector3f origin;
  explicit FloatPose(const Eigen::Isometry3d& world_from_gripper)
      : rt(world_from_gripper.linear().transpose().cast<float>()),
        origin(world_from_gripper.translation().cast<float>()) {}
};

}  // namespace

// The one per-point routine of both evaluators: identical code on identical points gives identical features.
template <class Acc>
static inline void accumulatePoint(const BoxSet& b, const FloatPose& fp, const Eigen::Vector3f& p_w,
                                   const Eigen::Vector3f& n_w, Acc& acc) {
  const Eigen::Vector3f p = fp.rt * (p_w - fp.origin);
  if (p.x() < b.bounds.min.x() || p.x() > b.bounds.max.x()) return;  // cheap reject: most points are far along Gx
  if (b.palm.contains(p) || b.left.contains(p) || b.right.contains(p)) {
    ++acc.collision;
    return;
  }
  if (!b.space.contains(p)) return;
  ++acc.space;
  acc.space_sum += p.cast<double>();
  acc.max_abs_y = std::max(acc.max_abs_y, std::abs(p.y() - b.space_centre.y()));
  const int q = (p.y() >= b.space_centre.y() ? 1 : 0) + (p.z() >= b.space_centre.z() ? 2 : 0);
  ++acc.quadrant[q];
  if (!b.target.contains(p)) return;
  ++acc.target;
  const Eigen::Vector3f n = fp.rt * n_w;
  if (std::isfinite(n.y())) {
    // theta = angle(Gy, n): 1 - cos^2(2 theta - pi/2) = cos^2(2 theta) = (2 cos^2 theta - 1)^2.
    const double c = static_cast<double>(n.y());
    const double c2 = 2.0 * c * c - 1.0;
    acc.normals += c2 * c2;
  }
}

GraspEvaluator::GraspEvaluator(const GripperModel& model, PreparedCloud::Ptr cloud, const PoseFrame& frame,
                               const EvaluationParams& params)
    : model_(model), cloud_(std::move(cloud)), frame_(frame), params_(params) {
  const Eigen::Vector3f pivot = model_.box(BoxId::kTarget).centre();
  // A rotation by a about the pivot moves a model point at distance rho by at most rho * a; the 1 mm slack covers
  // float rounding of the transforms.
  cache_margin_ = static_cast<float>(params_.cache_translation + params_.cache_yaw * model_.radiusAbout(pivot) + 1e-3);
}

Features GraspEvaluator::finish(const Accumulator& acc, const PoseOffset& s, const Eigen::Isometry3d& pose) const {
  Features f;
  f.target_points = acc.target;
  f.space_points = acc.space;
  f.collision_points = acc.collision;
  f.value[kPointCost] = std::pow(static_cast<double>(acc.target), 0.25);
  f.value[kNormals] = acc.normals;
  const unsigned qmin = *std::min_element(acc.quadrant.begin(), acc.quadrant.end());
  const unsigned qmax = *std::max_element(acc.quadrant.begin(), acc.quadrant.end());
  f.value[kSymmetry] = qmax == 0 ? 0.0 : static_cast<double>(qmin) / qmax * std::min(acc.space, 20u);
  const Eigen::Vector3d palm_front = model_.palmFrontCentre().cast<double>();
  if (acc.space > 0) {
    f.value[kCentroidError] = (acc.space_sum / acc.space - palm_front).norm();
  } else {
    // An empty hand scores as if the object sat at the fingertips, so this term never rewards emptiness.
    const Box& space = model_.box(BoxId::kSpace);
    f.value[kCentroidError] = space.max.x() - palm_front.x();
  }
  if (cloud_->hasTable()) {
    double lowest = std::numeric_limits<double>::infinity();
    for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
      for (const Eigen::Vector3f& c : model_.box(id).corners())
        lowest = std::min(lowest, (pose * c.cast<double>()).z());
    }
    // Below a micrometre is float rounding of a pose that rests exactly on the table, not a collision.
    const double depth = cloud_->tableHeight() - lowest;
    f.table_penetration = depth > 1e-6 ? depth : 0.0;
  }
  f.value[kCollisionCount] = acc.collision + params_.table_penalty_per_mm * f.table_penetration * 1000.0;
  f.value[kTranslationCost] = s.translation.squaredNorm();
  const double phi = std::abs(std::remainder(s.yaw, 2.0 * M_PI));
  f.value[kRotationCost] = std::pow(phi / M_PI_2, 10.0);
  const double width = acc.space > 0 ? 2.0 * acc.max_abs_y + 2.0 * params_.opening_margin : model_.maxOpening();
  f.opening = std::min(model_.maxOpening(), width);
  return f;
}

Features GraspEvaluator::evaluateBruteForce(const PoseOffset& s) const {
  const Eigen::Isometry3d pose = frame_.pose(s);
  const BoxSet boxes(model_);
  const FloatPose fp(pose);
  Accumulator acc;
  const auto& pts = cloud_->points();
  const auto& nrm = cloud_->normals();
  for (size_t i = 0; i < pts.size(); ++i) accumulatePoint(boxes, fp, pts[i], nrm[i], acc);
  return finish(acc, s, pose);
}

void GraspEvaluator::rebuildCache(const PoseOffset& s) {
  ++rebuilds_;
  cache_centre_ = s;
  cache_valid_ = true;
  cache_points_.clear();
  cache_normals_.clear();
  const Eigen::Isometry3d pose = frame_.pose(s);
  const Box grown = model_.bounds().inflated(cache_margin_);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const Eigen::Vector3f& c : grown.corners()) {
    const Eigen::Vector3f w = (pose * c.cast<double>()).cast<float>();
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  cloud_->boxSearch(lo, hi, scratch_);
  // Keep only the points inside a grown box of the model in frame G: the world AABB of a rotated model holds many
  // more. The target box lies inside the space box, so four boxes cover the model.
  std::array<Box, 4> grown_boxes = {
      model_.box(BoxId::kPalm).inflated(cache_margin_), model_.box(BoxId::kLeftFinger).inflated(cache_margin_),
      model_.box(BoxId::kRightFinger).inflated(cache_margin_), model_.box(BoxId::kSpace).inflated(cache_margin_)};
  const FloatPose fp(pose);
  const auto& pts = cloud_->points();
  const auto& nrm = cloud_->normals();
  for (int i : scratch_) {
    const Eigen::Vector3f p = fp.rt * (pts[i] - fp.origin);
    if (grown_boxes[0].contains(p) || grown_boxes[1].contains(p) || grown_boxes[2].contains(p) ||
        grown_boxes[3].contains(p)) {
      cache_points_.push_back(pts[i]);
      cache_normals_.push_back(nrm[i]);
    }
  }
}

Features GraspEvaluator::evaluate(const PoseOffset& s) {
  ++evaluations_;
  if (!cache_valid_ || (s.translation - cache_centre_.translation).norm() > params_.cache_translation ||
      std::abs(s.yaw - cache_centre_.yaw) > params_.cache_yaw) {
    rebuildCache(s);
  }
  const Eigen::Isometry3d pose = frame_.pose(s);
  const BoxSet boxes(model_);
  const FloatPose fp(pose);
  Accumulator acc;
  const size_t n = cache_points_.size();
  for (size_t i = 0; i < n; ++i) accumulatePoint(boxes, fp, cache_points_[i], cache_normals_[i], acc);
  return finish(acc, s, pose);
}

std::vector<int> GraspEvaluator::pointsInBox(const PoseOffset& s, BoxId id) const {
  return model_.pointsInBox(cloud_->points(), frame_.pose(s).cast<float>(), id);
}

}  // namespace grasp_adjust
