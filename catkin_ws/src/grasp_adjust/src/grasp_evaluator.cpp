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

/// Per-point sums of one evaluation, in integers so that they do not depend on the order of the points.
struct GraspEvaluator::Accumulator {
  unsigned target = 0;
  unsigned space = 0;
  unsigned collision = 0;
  std::array<unsigned, 4> quadrant{};
  int64_t normals = 0;                 // units of 2^-20
  std::array<int64_t, 3> space_sum{};  // units of 2^-20 m
  float max_abs_y = 0;
};

namespace {

constexpr float kCoordScale = 1048576.0f;   // 2^20: centroid sums in units of about 1 um
constexpr float kNormalScale = 1048576.0f;  // 2^20: normals terms lie in [0, 1]

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GRASP_ADJUST_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define GRASP_ADJUST_CLONES
#endif

/**
 * q = R^T p of points [begin, end) of @p cloud into @p out (four arrays: q x, q y, q z, and the normal's component
 * along Gy) from index @p at: the one rotation of cloud points all three evaluation paths use. A missing (NaN) normal
 * becomes 1/sqrt(2), an angle of 45 deg to Gy, whose normals term (2 c^2 - 1)^2 is below 2^-20 and so adds exactly
 * nothing, like the paper's 45-degree case. Branch-free on local copies of R so that GCC vectorises it (the
 * per-yaw view build was a scalar loop reloading R at every point: about 3x slower). Plain multiplies and adds (no FMA
 * in either clone), so every path gets bit-identical q.
 */
GRASP_ADJUST_CLONES void rotateLoop(size_t n, const float (&r)[9], const float* __restrict x, const float* __restrict y,
                                    const float* __restrict z, const float* __restrict nx, const float* __restrict ny,
                                    const float* __restrict nz, float* __restrict qx, float* __restrict qy,
                                    float* __restrict qz, float* __restrict ngy) {
  const float r0 = r[0], r1 = r[1], r2 = r[2], r3 = r[3], r4 = r[4], r5 = r[5], r6 = r[6], r7 = r[7], r8 = r[8];
  for (size_t k = 0; k < n; ++k) {
    qx[k] = r0 * x[k] + r1 * y[k] + r2 * z[k];
    qy[k] = r3 * x[k] + r4 * y[k] + r5 * z[k];
    qz[k] = r6 * x[k] + r7 * y[k] + r8 * z[k];
    const float g = r3 * nx[k] + r4 * ny[k] + r5 * nz[k];
    ngy[k] = g == g ? g : 0.70710678f;  // normals are unit or NaN, never infinite
  }
}

/// Copies slots [begin, end) of the four source arrays to the four destinations in one loop (rows are short: four
/// loops, one per array, took twice as long).
GRASP_ADJUST_CLONES void copyRange(uint32_t begin, uint32_t end, const float* __restrict s0, const float* __restrict s1,
                                   const float* __restrict s2, const float* __restrict s3, float* __restrict d0,
                                   float* __restrict d1, float* __restrict d2, float* __restrict d3) {
  const size_t n = end - begin;
  s0 += begin;
  s1 += begin;
  s2 += begin;
  s3 += begin;
  for (size_t k = 0; k < n; ++k) {
    d0[k] = s0[k];
    d1[k] = s1[k];
    d2[k] = s2[k];
    d3[k] = s3[k];
  }
}

inline void rotateInto(const PreparedCloud& cloud, const float (&r)[9], uint32_t begin, uint32_t end,
                       const std::array<float*, 4>& out, size_t at) {
  rotateLoop(end - begin, r, cloud.x() + begin, cloud.y() + begin, cloud.z() + begin, cloud.nx() + begin,
             cloud.ny() + begin, cloud.nz() + begin, out[0] + at, out[1] + at, out[2] + at, out[3] + at);
}

/// Integer sums of the fused kernel (see GraspEvaluator::Accumulator).
struct KernelSums {
  int64_t count[7] = {0, 0, 0, 0, 0, 0, 0};  // collision, space, target, quadrants 0-3
  int64_t sum[3] = {0, 0, 0};
  int64_t normals = 0;
  int32_t max_dy = 0;
};

/// Points per chunk of the kernel: small enough that int32 sums of 2^20-scaled terms (at most 2^20 each, a space
/// point lying within 1 m of G) cannot overflow, large enough that folding chunks costs nothing.
constexpr size_t kChunk = 1024;

/**
 * The per-point work of both evaluators, one branch-free loop that GCC vectorises (8 lanes where the CPU has AVX2,
 * chosen at load time): p_G = q - c, its box class (palm or finger: collision; else space, target), and masked
 * integer sums. Coordinates enter the sums truncated to 2^-20 m and the normals terms to 2^-20. Integer sums do not
 * depend on the order of the points, so any subset visited in any order gives the same features.
 */
/// The kernel's body. kFingerRows: the fingers and the space box share their x and z limits (the PR2 model), so
/// those four comparisons are made once for the three boxes (30 -> 22 comparisons per point).
template <bool kFingerRows>
inline __attribute__((always_inline)) void kernelBody(size_t n, const float* __restrict qx, const float* __restrict qy,
                                                      const float* __restrict qz, const float* __restrict ngy,
                                                      const float (&c)[3], const float (&boxes)[5][6], float ycentre,
                                                      float zcentre, KernelSums& out) {
  const float cx = c[0], cy = c[1], cz = c[2];
  float lim[5][6];
  for (int k = 0; k < 5; ++k) {
    for (int m = 0; m < 6; ++m) lim[k][m] = boxes[k][m];
  }
  int32_t collision = 0, space = 0, target = 0, q_up = 0, q_high = 0, q_both = 0, sx = 0, sy = 0, sz = 0, nsum = 0;
  int32_t max_dy = 0;
  for (size_t i = 0; i < n; ++i) {
    const float px = qx[i] - cx, py = qy[i] - cy, pz = qz[i] - cz;
    int32_t in[5];
    auto inside = [&](int k) {
      return static_cast<int32_t>(px >= lim[k][0]) & static_cast<int32_t>(px <= lim[k][1]) &
             static_cast<int32_t>(py >= lim[k][2]) & static_cast<int32_t>(py <= lim[k][3]) &
             static_cast<int32_t>(pz >= lim[k][4]) & static_cast<int32_t>(pz <= lim[k][5]);
    };
    in[0] = inside(0);
    in[4] = inside(4);
    if (kFingerRows) {
      const int32_t xz = static_cast<int32_t>(px >= lim[1][0]) & static_cast<int32_t>(px <= lim[1][1]) &
                         static_cast<int32_t>(pz >= lim[1][4]) & static_cast<int32_t>(pz <= lim[1][5]);
      for (int k = 1; k <= 3; ++k) {
        in[k] = xz & static_cast<int32_t>(py >= lim[k][2]) & static_cast<int32_t>(py <= lim[k][3]);
      }
    } else {
      for (int k = 1; k <= 3; ++k) in[k] = inside(k);
    }
    const int32_t col = in[0] | in[1] | in[2];
    const int32_t sp = in[3] & (1 - col);
    const int32_t tg = in[4] & sp;
    collision += col;
    space += sp;
    target += tg;
    // Quadrants from three sums: q3 = both, q1 = up - both, q2 = high - both, q0 = space - up - high + both.
    const int32_t up = sp & static_cast<int32_t>(py >= ycentre), high = sp & static_cast<int32_t>(pz >= zcentre);
    q_up += up;
    q_high += high;
    q_both += up & high;
    // Masks as arithmetic (no branches, so the loop vectorises); points are finite, so p * 0 is exactly 0.
    const float w = static_cast<float>(sp) * kCoordScale;
    sx += static_cast<int32_t>(px * w);
    sy += static_cast<int32_t>(py * w);
    sz += static_cast<int32_t>(pz * w);
    const int32_t dy = static_cast<int32_t>(std::fabs(py - ycentre) * w);
    max_dy = max_dy > dy ? max_dy : dy;
    // theta = angle(Gy, n): 1 - cos^2(2 theta - pi/2) = cos^2(2 theta) = (2 cos^2 theta - 1)^2.
    // (A NaN normal was stored as 1/sqrt(2), 45 deg, whose term truncates to 0.)
    const float g = ngy[i];
    const float c2 = 2.f * g * g - 1.f;
    nsum += static_cast<int32_t>(c2 * c2 * static_cast<float>(tg) * kNormalScale);
  }
  const int32_t counts[7] = {collision,     space,           target, space - q_up - q_high + q_both,
                             q_up - q_both, q_high - q_both, q_both};
  for (int k = 0; k < 7; ++k) out.count[k] += counts[k];
  out.sum[0] += sx;
  out.sum[1] += sy;
  out.sum[2] += sz;
  out.normals += nsum;
  out.max_dy = std::max(out.max_dy, max_dy);
}

/// The per-point work of both evaluators, one branch-free loop that GCC vectorises (8 lanes where the CPU has AVX2,
/// chosen at load time): see kernelBody.
GRASP_ADJUST_CLONES void kernelChunk(size_t n, const float* __restrict qx, const float* __restrict qy,
                                     const float* __restrict qz, const float* __restrict ngy, const float (&c)[3],
                                     const float (&boxes)[5][6], float ycentre, float zcentre, bool finger_rows,
                                     KernelSums& out) {
  if (finger_rows) {
    kernelBody<true>(n, qx, qy, qz, ngy, c, boxes, ycentre, zcentre, out);
  } else {
    kernelBody<false>(n, qx, qy, qz, ngy, c, boxes, ycentre, zcentre, out);
  }
}
#undef GRASP_ADJUST_CLONES

}  // namespace

GraspEvaluator::GraspEvaluator(const GripperModel& model, PreparedCloud::Ptr cloud, const PoseFrame& frame,
                               const EvaluationParams& params)
    : model_(model), cloud_(std::move(cloud)), frame_(frame), params_(params) {
  const BoxId ids[5] = {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger, BoxId::kSpace, BoxId::kTarget};
  for (int k = 0; k < 5; ++k) {
    const Box& b = model_.box(ids[k]);
    for (int a = 0; a < 3; ++a) {
      boxes_[k][2 * a] = b.min[a];
      boxes_[k][2 * a + 1] = b.max[a];
    }
  }
  bounds_ = model_.bounds();
  // Fingers and space box with the same x and z limits (the PR2 model) let the kernel share those comparisons.
  finger_rows_ = true;
  for (int k = 2; k <= 3; ++k) {
    for (int m : {0, 1, 4, 5}) finger_rows_ = finger_rows_ && boxes_[k][m] == boxes_[1][m];
  }
  params_.max_views = std::max(1, params_.max_views);
  params_.view_cell = std::max(1e-3, params_.view_cell);
  params_.view_after = std::max(1, params_.view_after);
}

void GraspEvaluator::rotationOf(const Eigen::Isometry3d& pose, float (&rt)[9], float (&c)[3]) const {
  const Eigen::Matrix3d r = pose.linear().transpose();
  const Eigen::Vector3d co = r * pose.translation();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rt[3 * i + j] = static_cast<float>(r(i, j));
    c[i] = static_cast<float>(co[i]);
  }
}

void GraspEvaluator::accumulate(size_t n, const float* qx, const float* qy, const float* qz, const float* ngy,
                                const float (&c)[3], Accumulator& acc) const {
  const float ycentre = 0.5f * (boxes_[3][2] + boxes_[3][3]);
  const float zcentre = 0.5f * (boxes_[3][4] + boxes_[3][5]);
  KernelSums sums;
  for (size_t start = 0; start < n; start += kChunk) {
    const size_t m = std::min(kChunk, n - start);
    kernelChunk(m, qx + start, qy + start, qz + start, ngy + start, c, boxes_, ycentre, zcentre, finger_rows_, sums);
  }
  acc.collision += static_cast<unsigned>(sums.count[0]);
  acc.space += static_cast<unsigned>(sums.count[1]);
  acc.target += static_cast<unsigned>(sums.count[2]);
  for (int k = 0; k < 4; ++k) acc.quadrant[k] += static_cast<unsigned>(sums.count[3 + k]);
  for (int a = 0; a < 3; ++a) acc.space_sum[a] += sums.sum[a];
  acc.normals += sums.normals;
  acc.max_abs_y = std::max(acc.max_abs_y, static_cast<float>(sums.max_dy) / kCoordScale);
}

Features GraspEvaluator::finish(const Accumulator& acc, const PoseOffset& s, const Eigen::Isometry3d& pose) const {
  Features f;
  f.target_points = acc.target;
  f.space_points = acc.space;
  f.collision_points = acc.collision;
  f.value[kPointCost] = std::sqrt(std::sqrt(static_cast<double>(acc.target)));
  f.value[kNormals] = static_cast<double>(acc.normals) / static_cast<double>(kNormalScale);
  const unsigned qmin = *std::min_element(acc.quadrant.begin(), acc.quadrant.end());
  const unsigned qmax = *std::max_element(acc.quadrant.begin(), acc.quadrant.end());
  f.value[kSymmetry] = qmax == 0 ? 0.0 : static_cast<double>(qmin) / qmax * std::min(acc.space, 20u);
  const Eigen::Vector3d palm_front = model_.palmFrontCentre().cast<double>();
  if (acc.space > 0) {
    const Eigen::Vector3d centroid(acc.space_sum[0], acc.space_sum[1], acc.space_sum[2]);
    f.value[kCentroidError] = (centroid / (static_cast<double>(kCoordScale) * acc.space) - palm_front).norm();
  } else {
    // An empty hand scores as if the object sat at the fingertips, so this term never rewards emptiness.
    f.value[kCentroidError] = model_.box(BoxId::kSpace).max.x() - palm_front.x();
  }
  if (cloud_->hasTable()) {
    // Lowest corner of the palm and fingers: per box, the minimum of a linear function over its corners.
    double lowest = std::numeric_limits<double>::infinity();
    for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
      const Box& b = model_.box(id);
      double z = pose.translation().z();
      for (int a = 0; a < 3; ++a) {
        const double r = pose.linear()(2, a);
        z += std::min(r * b.min[a], r * b.max[a]);
      }
      lowest = std::min(lowest, z);
    }
    // Below a micrometre is float rounding of a pose that rests exactly on the table, not a collision.
    const double depth = cloud_->tableHeight() - lowest;
    f.table_penetration = depth > 1e-6 ? depth : 0.0;
  }
  f.value[kCollisionCount] = acc.collision + params_.table_penalty_per_mm * f.table_penetration * 1000.0;
  f.value[kTranslationCost] = s.translation.squaredNorm();
  const double phi = std::abs(std::remainder(s.yaw, 2.0 * M_PI));
  const double x = phi / M_PI_2, x2 = x * x, x4 = x2 * x2;
  f.value[kRotationCost] = x4 * x4 * x2;  // (phi / (pi/2))^10
  const double width = acc.space > 0 ? 2.0 * acc.max_abs_y + 2.0 * params_.opening_margin : model_.maxOpening();
  f.opening = std::min(model_.maxOpening(), width);
  return f;
}

Features GraspEvaluator::evaluateBruteForce(const PoseOffset& s) const {
  const Eigen::Isometry3d pose = frame_.pose(s);
  float rt[9], c[3];
  rotationOf(pose, rt, c);
  const PreparedCloud& cloud = *cloud_;
  const size_t n = cloud.size();
  std::vector<float> qx(n), qy(n), qz(n), ngy(n);
  rotateInto(cloud, rt, 0, static_cast<uint32_t>(n), {qx.data(), qy.data(), qz.data(), ngy.data()}, 0);
  Accumulator acc;
  accumulate(n, qx.data(), qy.data(), qz.data(), ngy.data(), c, acc);
  return finish(acc, s, pose);
}

GraspEvaluator::View& GraspEvaluator::viewFor(double yaw) {
  ++views_built_;
  View* view;
  if (static_cast<int>(views_.size()) < params_.max_views) {
    views_.emplace_back();
    view = &views_.back();
  } else {
    view = &*std::min_element(views_.begin(), views_.end(),
                              [](const View& a, const View& b) { return a.last_use < b.last_use; });
  }
  View& v = *view;
  v.yaw = yaw;
  PoseOffset at;
  at.yaw = yaw;
  float c[3];
  rotationOf(frame_.pose(at), v.rt, c);
  const PreparedCloud& cloud = *cloud_;
  const size_t n = cloud.size();
  for (auto& d : v.data) d.resize(n);
  for (auto& d : gather_) d.resize(std::max(d.size(), n));
  float* qx = gather_[0].data();
  float* qy = gather_[1].data();
  float* qz = gather_[2].data();
  float* ngy = gather_[3].data();
  rotateInto(cloud, v.rt, 0, static_cast<uint32_t>(n), {qx, qy, qz, ngy}, 0);
  // Grid over q, at most 2^20 cells.
  v.grid.build(n, qx, qy, qz, static_cast<float>(params_.view_cell), size_t{1} << 20, order_);
  for (size_t slot = 0; slot < order_.size(); ++slot) {
    const uint32_t i = order_[slot];
    v.data[0][slot] = qx[i];
    v.data[1][slot] = qy[i];
    v.data[2][slot] = qz[i];
    v.data[3][slot] = ngy[i];
  }
  return v;
}

Features GraspEvaluator::evaluateDirect(const PoseOffset& s, const Eigen::Isometry3d& pose, const float (&rt)[9],
                                        const float (&c)[3]) {
  // The world box around the posed model (corners in double, grown by 1 mm for the float rotation below).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const Eigen::Vector3f& corner : bounds_.inflated(1e-3f).corners()) {
    const Eigen::Vector3f w = (pose * corner.cast<double>()).cast<float>();
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  const PreparedCloud& cloud = *cloud_;
  size_t count = 0;
  cloud.forEachCellRange(lo, hi, [&](uint32_t begin, uint32_t end) {
    for (auto& d : gather_) {
      if (d.size() < count + (end - begin)) d.resize(std::max<size_t>(2 * d.size(), count + (end - begin)));
    }
    rotateInto(cloud, rt, begin, end, {gather_[0].data(), gather_[1].data(), gather_[2].data(), gather_[3].data()},
               count);
    count += end - begin;
  });
  Accumulator acc;
  accumulate(count, gather_[0].data(), gather_[1].data(), gather_[2].data(), gather_[3].data(), c, acc);
  last_visited_ = count;
  total_visited_ += count;
  return finish(acc, s, pose);
}

void GraspEvaluator::rowRanges(const View& v, const float (&cmin)[3], const float (&cmax)[3]) {
  // Every pose with c in [cmin, cmax] has its boxes in q within [box + cmin, box + cmax]: the grid rows under that,
  // reading along Gx only the boxes that reach each row's (y, z) cells (fingers and space are thinner than the
  // palm, so rows beside them stop at the palm front).
  ranges_.clear();
  if (v.grid.empty()) return;
  const CellGrid& g = v.grid;
  const Box& b = bounds_;
  for (int a = 0; a < 3; ++a) {
    if (b.max[a] + cmax[a] < g.origin[a] || b.min[a] + cmin[a] > g.origin[a] + g.dims[a] * g.cell) return;
  }
  // Cells each box can reach, per axis: a point inside a box lies in a cell between those of the box's shifted
  // limits, because the grid's cell of a coordinate grows with it. (Palm, fingers, space: the target lies inside
  // the space box.)
  int cells[4][3][2];
  for (int box = 0; box < 4; ++box) {
    for (int a = 0; a < 3; ++a) {
      cells[box][a][0] = g.cellOf(boxes_[box][2 * a] + cmin[a], a);
      cells[box][a][1] = g.cellOf(boxes_[box][2 * a + 1] + cmax[a], a);
    }
  }
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = g.cellOf(b.min[a] + cmin[a], a);
    hi[a] = g.cellOf(b.max[a] + cmax[a], a);
  }
  // First and last cell along Gx per set (mask) of the boxes that reach a row.
  int x_cells[16][2];
  for (int mask = 1; mask < 16; ++mask) {
    x_cells[mask][0] = hi[0] + 1;
    x_cells[mask][1] = lo[0] - 1;
    for (int box = 0; box < 4; ++box) {
      if (!(mask & (1 << box))) continue;
      x_cells[mask][0] = std::min(x_cells[mask][0], cells[box][0][0]);
      x_cells[mask][1] = std::max(x_cells[mask][1], cells[box][0][1]);
    }
  }
  for (int k = lo[2]; k <= hi[2]; ++k) {
    int in_z = 0;
    for (int box = 0; box < 4; ++box) in_z |= (cells[box][2][0] <= k && k <= cells[box][2][1]) << box;
    if (!in_z) continue;
    for (int j = lo[1]; j <= hi[1]; ++j) {
      int in_row = 0;
      for (int box = 0; box < 4; ++box) in_row |= (cells[box][1][0] <= j && j <= cells[box][1][1]) << box;
      in_row &= in_z;
      if (!in_row) continue;
      const int x0 = x_cells[in_row][0], x1 = x_cells[in_row][1];
      const uint32_t begin = g.offset(x0, j, k), end = g.endOffset(x1, j, k);
      if (begin < end) ranges_.emplace_back(begin, end);
    }
  }
}

size_t GraspEvaluator::gatherRanges(const View& v) {
  size_t count = 0;
  float* out[4] = {gather_[0].data(), gather_[1].data(), gather_[2].data(), gather_[3].data()};
  for (const auto& r : ranges_) {
    copyRange(r.first, r.second, v.data[0].data(), v.data[1].data(), v.data[2].data(), v.data[3].data(), out[0] + count,
              out[1] + count, out[2] + count, out[3] + count);
    count += r.second - r.first;
  }
  return count;
}

GraspEvaluator::View* GraspEvaluator::viewToUse(double yaw, size_t poses) {
  for (View& v : views_) {
    if (v.yaw == yaw) return &v;
  }
  // A view pays for its build only over many poses of one yaw: evaluate directly until the yaw has come often.
  size_t& uses = yaw_uses_[yaw];
  uses += poses;
  if (uses < static_cast<size_t>(params_.view_after)) return nullptr;
  return &viewFor(yaw);
}

Features GraspEvaluator::evaluate(const PoseOffset& s) {
  std::vector<Features> out;
  evaluateSameYaw({s}, out);
  return out.front();
}

void GraspEvaluator::evaluateSameYaw(const std::vector<PoseOffset>& poses, std::vector<Features>& out) {
  out.clear();
  if (poses.empty()) return;
  const bool same_yaw =
      std::all_of(poses.begin(), poses.end(), [&](const PoseOffset& p) { return p.yaw == poses.front().yaw; });
  if (!same_yaw) {
    std::vector<Features> one;
    for (const PoseOffset& s : poses) {
      evaluateSameYaw({s}, one);
      out.push_back(one.front());
    }
    return;
  }
  evaluations_ += poses.size();
  View* v = viewToUse(poses.front().yaw, poses.size());
  std::vector<Eigen::Isometry3d> pose(poses.size());
  std::vector<std::array<float, 3>> c(poses.size());
  float rt[9];
  for (size_t k = 0; k < poses.size(); ++k) {
    pose[k] = frame_.pose(poses[k]);
    float ck[3];
    rotationOf(pose[k], rt, ck);
    c[k] = {ck[0], ck[1], ck[2]};
    if (!v) out.push_back(evaluateDirect(poses[k], pose[k], rt, ck));
  }
  if (!v) return;
  v->last_use = evaluations_;
  float cmin[3], cmax[3];
  for (int a = 0; a < 3; ++a) {
    cmin[a] = cmax[a] = c[0][a];
    for (const auto& ck : c) {
      cmin[a] = std::min(cmin[a], ck[a]);
      cmax[a] = std::max(cmax[a], ck[a]);
    }
  }
  rowRanges(*v, cmin, cmax);
  // One gather under the union of the poses' boxes, then one kernel run per pose over it: each run still sums
  // exactly the points in its own boxes, so the features are those of single evaluations. (Running the kernel on
  // the view's rows in place, without the copy, was slower even for one pose: rows of about 20 points leave the
  // vectorised loop mostly in its scalar remainder.)
  const size_t count = gatherRanges(*v);
  for (size_t k = 0; k < poses.size(); ++k) {
    Accumulator acc;
    const float ck[3] = {c[k][0], c[k][1], c[k][2]};
    if (count > 0) {
      accumulate(count, gather_[0].data(), gather_[1].data(), gather_[2].data(), gather_[3].data(), ck, acc);
    }
    last_visited_ = count;
    total_visited_ += count;
    out.push_back(finish(acc, poses[k], pose[k]));
  }
}

std::vector<int> GraspEvaluator::pointsInBox(const PoseOffset& s, BoxId id) const {
  return model_.pointsInBox(cloud_->points(), frame_.pose(s).cast<float>(), id);
}

}  // namespace grasp_adjust
