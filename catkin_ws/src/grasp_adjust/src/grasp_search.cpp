#include "grasp_adjust/grasp_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

namespace grasp_adjust {

std::pair<Eigen::Vector3d, Eigen::Vector3d> gridAxes(const Eigen::Isometry3d& intended) {
  const Eigen::Vector3d approach = intended.linear().col(0);
  // Mostly vertical approach (top grasp): the grid lies on the table plane. Otherwise (side grasp) it spans the
  // horizontal direction across the approach and the vertical.
  if (std::abs(approach.z()) > std::sqrt(0.5)) return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(approach);
  across.normalize();
  return {across, Eigen::Vector3d::UnitZ()};
}

namespace {
/// Whether two yaws are one within duplicate_yaw (the turn's wrap folded).
bool sameYaw(double a, double b, const SearchParams& params) {
  return std::abs(std::remainder(a - b, 2 * M_PI)) < params.duplicate_yaw;
}
}  // namespace

std::vector<PoseOffset> startPoses(SearchMode mode, const PoseFrame& frame, const SearchParams& params,
                                   const std::vector<PoseOffset>& face_starts) {
  std::vector<PoseOffset> out;
  if (mode == SearchMode::kSinglePose) {
    out.emplace_back();
    return out;
  }
  // The start yaws with their grid centres, moved into the allowed window; two that land on the same end are one.
  std::vector<PoseOffset> centres;
  for (const double yaw : {0.0, params.rotation_offset, -params.rotation_offset}) {
    PoseOffset c;
    c.yaw = std::min(std::max(yaw, params.min_yaw), params.max_yaw);
    if (std::none_of(centres.begin(), centres.end(), [&](const PoseOffset& o) { return o.yaw == c.yaw; }))
      centres.push_back(c);
  }
  // Then the face starts, unless one of the others is (nearly) at its yaw already; a local search keeps its centre
  // at the intended pose, as it stays near it.
  for (PoseOffset c : face_starts) {
    // A face start outside the yaw window is dropped, not moved to its end: its grid centre belongs to its yaw.
    if (c.yaw < params.min_yaw || c.yaw > params.max_yaw) continue;
    if (mode == SearchMode::kLocal) c.translation.setZero();
    const bool near =
        std::any_of(centres.begin(), centres.end(), [&](const PoseOffset& o) { return sameYaw(o.yaw, c.yaw, params); });
    if (!near) centres.push_back(c);
  }
  if (mode == SearchMode::kLocal) {
    out = centres;
  } else {
    const auto axes = gridAxes(frame.intended());
    const double half = 0.5 * (params.grid_size - 1);
    for (int i = 0; i < params.grid_size; ++i) {
      for (int j = 0; j < params.grid_size; ++j) {
        for (const PoseOffset& c : centres) {
          PoseOffset s = c;
          s.translation += (i - half) * params.grid_cell * axes.first + (j - half) * params.grid_cell * axes.second;
          out.push_back(s);
        }
      }
    }
  }
  if (!params.pivot_region.isEmpty()) {
    // Pivots outside the region move to its nearest point; starts that meet there are one start.
    std::vector<PoseOffset> inside;
    for (PoseOffset s : out) {
      const Eigen::Vector3d pivot = frame.pivotWorld() + s.translation;
      s.translation =
          pivot.cwiseMax(params.pivot_region.min()).cwiseMin(params.pivot_region.max()) - frame.pivotWorld();
      const bool seen = std::any_of(inside.begin(), inside.end(), [&](const PoseOffset& o) {
        return o.yaw == s.yaw && (o.translation - s.translation).norm() < 1e-9;
      });
      if (!seen) inside.push_back(s);
    }
    out.swap(inside);
  }
  return out;
}

namespace {

/// Whether a cloud point may belong to an object the search around a frame is for (recentring, face yaws).
class ObjectPoints {
 public:
  ObjectPoints(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params)
      : params_(params),
        pivot_(frame.pivotWorld().cast<float>()),
        approach_(frame.intended().linear().col(0).cast<float>()),
        depth_(static_cast<float>(params.recentre_depth)),
        low_(cloud.hasTable() ? static_cast<float>(cloud.tableHeight() + params.recentre_height)
                              : -std::numeric_limits<float>::infinity()) {}

  bool operator()(const Eigen::Vector3f& p) const {
    // Points more than recentre_depth behind the pivot along the approach lie between it and the camera, where the
    // objects to grasp are not, but the stereo mismatches at the edges of the hand's own fingers are. And only what
    // rises recentre_height above the table is an object: the table's own stereo noise, seen at a grazing angle
    // near its edge, lies within a centimetre of it. Outside the pivot region is another object than the one the
    // caller wants.
    return (p - pivot_).dot(approach_) >= -depth_ && p.z() >= low_ && params_.pivotAllowed(p.cast<double>());
  }

 private:
  const SearchParams& params_;
  Eigen::Vector3f pivot_, approach_;
  float depth_, low_;
};

}  // namespace

std::vector<PoseOffset> faceStarts(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params) {
  std::vector<PoseOffset> out;
  if (params.face_yaws <= 0 || cloud.empty()) return out;
  // The yaw turns Gy about the vertical; with Gy steep no yaw squares it with a wall.
  const Eigen::Vector3d gy = frame.intended().linear().col(1);
  if (std::hypot(gy.x(), gy.y()) < 0.5) return out;
  const double reference = std::atan2(gy.y(), gy.x());
  // Histogram of the walls' normal directions relative to Gy, over the quarter turn that repeats on a box (a wall
  // squared with Gy or with Gx is one yaw), in 2-degree bins.
  constexpr int kBins = 45;
  constexpr double kPeriod = M_PI / 2;
  constexpr float kMaxNormalZ = 0.5f;  // steeper normals belong to tops and the table, which no yaw squares
  std::array<double, kBins> count{};
  std::array<double, kBins> sum_angle{};        // per bin, for the peak's mean
  std::vector<std::pair<uint32_t, int>> walls;  // wall points: cloud index and bin
  const ObjectPoints object(cloud, frame, params);
  const Eigen::Vector2f pivot = frame.pivotWorld().head<2>().cast<float>();
  const float r2 = static_cast<float>(params.face_radius * params.face_radius);
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points()[i];
    const Eigen::Vector3f& n = cloud.normals()[i];
    if (!n.allFinite() || std::abs(n.z()) > kMaxNormalZ) continue;
    if ((p.head<2>() - pivot).squaredNorm() > r2 || !object(p)) continue;
    double a = std::atan2(n.y(), n.x()) - reference;
    a -= kPeriod * std::floor(a / kPeriod);  // [0, period)
    const int b = std::min(kBins - 1, static_cast<int>(a / kPeriod * kBins));
    count[b] += 1;
    sum_angle[b] += a;
    walls.emplace_back(static_cast<uint32_t>(i), b);
  }
  // Peaks of the counts within +-2 bins (a wall's normals spread by a few degrees), at least min_space_points (and
  // one), more than kPeakExclusion bins (10 deg) apart; each is the mean angle of its window, folded to [-45, 45).
  constexpr int kHalfWindow = 2;
  std::array<double, kBins> window{};
  for (int b = 0; b < kBins; ++b) {
    for (int d = -kHalfWindow; d <= kHalfWindow; ++d) window[b] += count[(b + d + kBins) % kBins];
  }
  // A further peak must hold a quarter of the first's points: a single box's edges and the noise of its normals
  // scatter a few tens of points over the other directions.
  constexpr double kFurtherPeak = 0.25;
  // Walls whose normal lies within 45 deg of the turned approach face the hand: the grid centres on them.
  constexpr double kFacing = M_SQRT1_2;
  constexpr int kPeakExclusion = 5;
  const double min_peak = std::max(1.0, static_cast<double>(params.min_space_points));
  const Eigen::Vector3d approach = frame.intended().linear().col(0);
  double first = 0;
  std::array<bool, kBins> used{};
  for (int peak = 0; peak < params.face_yaws; ++peak) {
    int best = -1;
    for (int b = 0; b < kBins; ++b) {
      if (!used[b] && (best < 0 || window[b] > window[best])) best = b;
    }
    if (best < 0 || window[best] < min_peak || window[best] < kFurtherPeak * first) break;
    if (peak == 0) first = window[best];
    double sx = 0, sy = 0;  // circular mean over the window (it may wrap at the period's ends)
    for (int d = -kHalfWindow; d <= kHalfWindow; ++d) {
      const int b = (best + d + kBins) % kBins;
      if (count[b] == 0) continue;
      const double mean = sum_angle[b] / count[b] * (2 * M_PI / kPeriod);
      sx += count[b] * std::cos(mean);
      sy += count[b] * std::sin(mean);
    }
    PoseOffset start;
    start.yaw = std::atan2(sy, sx) * (kPeriod / (2 * M_PI));  // (-period/2, period/2]
    if (start.yaw >= kPeriod / 2) start.yaw -= kPeriod;
    // The grid's centre: across the turned approach, on the middle of the peak's walls that face the hand (a side
    // grasp's near face), or of all of them (a top grasp's approach faces none); the height stays. A hand squared
    // with a face clears it by a few millimetres only (the tea box's 7.5 cm in the 9 cm opening), and a start
    // between the paper's 3 cm grid lines meets the face with a fingertip, whose descent backs off and loses it.
    const Eigen::Vector3d turned = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()) * approach;
    Eigen::Vector3d facing_sum = Eigen::Vector3d::Zero(), all_sum = Eigen::Vector3d::Zero();
    size_t facing = 0, all = 0;
    for (const auto& w : walls) {
      const int d = std::abs(w.second - best);
      if (std::min(d, kBins - d) > kHalfWindow) continue;
      const Eigen::Vector3d p = cloud.points()[w.first].cast<double>();
      all_sum += p;
      ++all;
      if (std::abs(cloud.normals()[w.first].cast<double>().dot(turned)) > kFacing) {
        facing_sum += p;
        ++facing;
      }
    }
    if (all == 0) break;  // not with window[best] >= 1; kept so a change there cannot divide by zero
    const Eigen::Vector3d middle = facing > 0 && facing >= params.min_space_points
                                       ? Eigen::Vector3d(facing_sum / static_cast<double>(facing))
                                       : Eigen::Vector3d(all_sum / static_cast<double>(all));
    // Horizontal and across the turned approach's horizontal part (none for a top grasp: any horizontal shift).
    Eigen::Vector3d shift = middle - frame.pivotWorld();
    shift.z() = 0;
    const Eigen::Vector3d ahead(turned.x(), turned.y(), 0.0);
    if (ahead.norm() > 1e-6) shift -= shift.dot(ahead.normalized()) * ahead.normalized();
    start.translation = shift;
    out.push_back(start);
    for (int d = -kPeakExclusion; d <= kPeakExclusion; ++d) used[(best + d + kBins) % kBins] = true;
  }
  return out;
}

bool recentredIntended(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params,
                       Eigen::Isometry3d* moved) {
  const auto axes = gridAxes(frame.intended());
  const Eigen::Vector3f a1 = axes.first.cast<float>(), a2 = axes.second.cast<float>();
  const Eigen::Vector3f pivot = frame.pivotWorld().cast<float>();
  const ObjectPoints object(cloud, frame, params);
  std::vector<Eigen::Vector2f> q;  // points in the grid plane, relative to the pivot
  q.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud.points()) {
    if (object(p)) q.emplace_back((p - pivot).dot(a1), (p - pivot).dot(a2));
  }
  std::vector<uint32_t> order(q.size());
  for (uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return q[a].squaredNorm() < q[b].squaredNorm(); });
  const float r2 = static_cast<float>(params.recentre_radius * params.recentre_radius);
  std::vector<bool> rejected(q.size(), false);
  // Mean shift from the nearest point: the centroid of the points within the radius, moved until it settles, so it
  // climbs from the object's near rim to its middle without reaching past it to a neighbour. A window that ends
  // with fewer points than a viable grasp needs in its space box is speckle (stereo mismatches at the fingers'
  // edges): its points are set aside and the next nearest point seeds again.
  for (int seeds = 0; seeds < 20; ++seeds) {
    const auto seed = std::find_if(order.begin(), order.end(), [&](uint32_t k) { return !rejected[k]; });
    if (seed == order.end()) return false;
    Eigen::Vector2f centre = q[*seed];
    size_t n = 0;
    for (int iteration = 0; iteration < 10; ++iteration) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      n = 0;
      for (const Eigen::Vector2f& p : q) {
        if ((p - centre).squaredNorm() > r2) continue;
        sum += p.cast<double>();
        ++n;
      }
      if (n == 0) break;  // not on the first pass (the seed itself); later, the window is centred on its own mean
      const Eigen::Vector2f next = (sum / static_cast<double>(n)).cast<float>();
      const bool settled = (next - centre).norm() < 1e-3f;
      centre = next;
      if (settled) break;
    }
    if (n < params.min_space_points) {
      for (size_t k = 0; k < q.size(); ++k) {
        if ((q[k] - centre).squaredNorm() <= r2 || (q[k] - q[*seed]).squaredNorm() <= r2) rejected[k] = true;
      }
      rejected[*seed] = true;
      continue;
    }
    if (centre.norm() < params.grid_cell || centre.norm() > params.recentre_max_shift) return false;
    *moved = Eigen::Translation3d(static_cast<double>(centre.x()) * axes.first +
                                  static_cast<double>(centre.y()) * axes.second) *
             frame.intended();
    return true;
  }
  return false;
}

std::string validate(const SearchParams& p) {
  if (p.grid_size < 1 || p.grid_size > 101) return "grid_size must be in 1..101";
  if (!(p.grid_cell > 0 && p.grid_cell < 1)) return "grid_cell must be in (0, 1) m";
  if (!(p.translation_step > 0 && p.translation_step < 0.1)) return "translation_step must be in (0, 0.1) m";
  if (!(p.rotation_step > 0 && p.rotation_step < 1)) return "rotation_step must be in (0, 1) rad";
  if (!(std::abs(p.rotation_offset) <= M_PI)) return "rotation_offset must be in [-pi, pi]";
  if (p.coarse_steps < 0 || p.max_deep_steps < 0) return "step counts must not be negative";
  if (p.deep_candidates < 1) return "deep_candidates must be at least 1";
  if (std::isnan(p.min_yaw) || std::isnan(p.max_yaw) || !(p.min_yaw <= p.max_yaw))
    return "the yaw window [min_yaw, max_yaw] must not be empty";
  if (!(p.recentre_radius > 0 && p.recentre_radius < 1)) return "recentre_radius must be in (0, 1) m";
  if (!(p.recentre_depth > 0)) return "recentre_depth must be > 0 m";
  if (!(p.recentre_height >= 0)) return "recentre_height must be >= 0 m";
  if (!(p.recentre_max_shift > 0)) return "recentre_max_shift must be > 0 m";
  if (!(p.max_advance >= 0 && p.max_advance <= 0.5)) return "max_advance must be in [0, 0.5] m";
  if (!(p.advance_step > 0 && p.advance_step <= 0.1)) return "advance_step must be in (0, 0.1] m";
  if (p.face_yaws < 0 || p.face_yaws > 8) return "face_yaws must be in 0..8";
  if (!(p.max_outside_region >= 0 && p.max_outside_region <= 1)) return "max_outside_region must be in [0, 1]";
  if (!(p.face_radius > 0 && p.face_radius <= 1)) return "face_radius must be in (0, 1] m";
  // pi (within the 1e-4 of a rounded 3.1416) and more: unbounded.
  if (!(p.max_approach_turn > 0 && p.max_approach_turn <= M_PI + 1e-4))
    return "max_approach_turn must be in (0, pi] rad";
  if (!p.pivot_region.isEmpty() && !(p.pivot_region.min().allFinite() && p.pivot_region.max().allFinite()))
    return "pivot_region must have finite corners";
  return {};
}

std::pair<double, double> approachYawWindow(const Eigen::Isometry3d& intended, const SearchParams& params) {
  // A yaw psi turns Gx = (h, gz), |h|^2 = 1 - gz^2, to one whose dot product with it is |h|^2 cos(psi) + gz^2.
  const double gz = intended.linear()(2, 0);
  const double h2 = 1.0 - gz * gz;
  double limit = std::numeric_limits<double>::infinity();
  if (h2 > 1e-9 && params.max_approach_turn < M_PI) {
    const double c = (std::cos(params.max_approach_turn) - gz * gz) / h2;
    if (c > -1.0) limit = std::acos(std::min(1.0, c));
  }
  return {std::max(params.min_yaw, -limit), std::min(params.max_yaw, limit)};
}

bool samePose(const PoseOffset& a, const PoseOffset& b, const SearchParams& params) {
  return (a.translation - b.translation).norm() < params.duplicate_translation && sameYaw(a.yaw, b.yaw, params);
}

std::vector<GraspResult> deepCandidates(const std::vector<GraspResult>& coarse, const std::vector<double>& start_yaws,
                                        const SearchParams& params) {
  std::vector<size_t> order(coarse.size());
  // One start yaw per result is the contract; without it, the paper's queue (by cost) is all that can be done.
  const bool per_yaw = params.deep_every_start_yaw && start_yaws.size() == coarse.size();
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return coarse[a].cost < coarse[b].cost; });
  const size_t p = static_cast<size_t>(params.deep_candidates);
  std::vector<GraspResult> out;
  if (!per_yaw) {
    for (size_t k = 0; k < order.size() && out.size() < p; ++k) out.push_back(coarse[order[k]]);
    return out;
  }
  std::vector<bool> taken(coarse.size(), false);
  std::vector<double> yaws_taken;
  auto take = [&](size_t i) {
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const GraspResult& kept) {
      return samePose(kept.offset, coarse[i].offset, params);
    });
    taken[i] = true;  // a duplicate is not taken later either
    if (!duplicate) out.push_back(coarse[i]);
    return !duplicate;
  };
  // First the best of each start yaw, in the order of their costs; then the rest by cost.
  for (size_t k = 0; k < order.size() && out.size() < p; ++k) {
    const size_t i = order[k];
    if (std::find(yaws_taken.begin(), yaws_taken.end(), start_yaws[i]) != yaws_taken.end()) continue;
    if (take(i)) yaws_taken.push_back(start_yaws[i]);
  }
  for (size_t k = 0; k < order.size() && out.size() < p; ++k) {
    if (!taken[order[k]]) take(order[k]);
  }
  std::stable_sort(out.begin(), out.end(), [](const GraspResult& a, const GraspResult& b) { return a.cost < b.cost; });
  return out;
}

bool isViable(const Features& f, const SearchParams& params) {
  return f.space_points >= params.min_space_points && f.target_points >= params.min_target_points &&
         f.collision_points <= params.max_collision_points && f.table_penetration <= 0.0;
}

namespace {
/// With a pivot region, whether the points between the fingers are the region's (SearchParams::max_outside_region).
bool holdsTheRegion(const GraspEvaluator& ev, const PoseOffset& s, const SearchParams& params) {
  if (params.pivot_region.isEmpty()) return true;
  const std::vector<int> held = ev.pointsInBox(s, BoxId::kSpace);
  const auto& points = ev.cloud().points();
  const size_t outside = std::count_if(held.begin(), held.end(), [&](int i) {
    return !params.pivot_region.contains(points[static_cast<size_t>(i)].cast<double>());
  });
  return static_cast<double>(outside) <= params.max_outside_region * static_cast<double>(held.size());
}

GraspResult evaluateResult(GraspEvaluator& ev, const PoseOffset& s) {
  GraspResult r;
  r.offset = s;
  r.features = ev.evaluate(s);
  r.cost = ev.cost(r.features);
  return r;
}
}  // namespace

PoseMemo::Key PoseMemo::keyOf(const PoseOffset& s) {
  return {std::llround(s.translation.x() * 1e9), std::llround(s.translation.y() * 1e9),
          std::llround(s.translation.z() * 1e9), std::llround(s.yaw * 1e9)};
}

size_t PoseMemo::hashOf(const Key& k) {
  // splitmix64's finaliser on a running combination: neighbouring lattice keys land far apart.
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (long long v : k) {
    h ^= static_cast<uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
  }
  return static_cast<size_t>(h);
}

size_t PoseMemo::slotOf(const Key& k) const {
  const size_t mask = slots_.size() - 1;
  for (size_t i = hashOf(k) & mask;; i = (i + 1) & mask) {
    if (slots_[i] < 0 || keys_[slots_[i]] == k) return i;
  }
}

void PoseMemo::grow() {
  slots_.assign(std::max<size_t>(4096, 2 * slots_.size()), -1);
  for (size_t n = 0; n < keys_.size(); ++n) slots_[slotOf(keys_[n])] = static_cast<int32_t>(n);
}

const GraspResult* PoseMemo::find(const PoseOffset& s, bool count_revisit) {
  if (slots_.empty()) return nullptr;
  const int32_t n = slots_[slotOf(keyOf(s))];
  if (n < 0) return nullptr;
  hits_ += count_revisit ? 1 : 0;
  return &results_[n];
}

const GraspResult& PoseMemo::put(const PoseOffset& s, const GraspResult& r) {
  if (2 * (keys_.size() + 1) > slots_.size()) grow();
  const Key k = keyOf(s);
  int32_t& slot = slots_[slotOf(k)];
  if (slot >= 0) return results_[slot] = r;
  slot = static_cast<int32_t>(keys_.size());
  keys_.push_back(k);
  results_.push_back(r);
  return results_.back();
}

const GraspResult& PoseMemo::get(GraspEvaluator& ev, const PoseOffset& s) {
  if (const GraspResult* r = find(s)) return *r;
  return put(s, evaluateResult(ev, s));
}

bool descentStep(GraspEvaluator& ev, const SearchParams& params, GraspResult& current, PoseMemo& memo) {
  bool improved = false;
  static constexpr int kProbes[4] = {-2, -1, 1, 2};
  std::vector<PoseOffset> fresh;
  std::vector<Features> features;
  for (int dim = 0; dim < 4; ++dim) {
    PoseOffset probe[4];
    for (int p = 0; p < 4; ++p) {
      probe[p] = current.offset;
      if (dim < 3) {
        probe[p].translation[dim] += kProbes[p] * params.translation_step;
      } else {
        // Snapped to a nanoradian lattice: different descent paths to the same yaw then meet exactly, so they share
        // the evaluator's per-yaw view.
        probe[p].yaw = std::nearbyint((probe[p].yaw + kProbes[p] * params.rotation_step) * 1e9) * 1e-9;
      }
    }
    // The probes not seen before, scored together (translation probes share a yaw and one gather); a yaw outside
    // the window is not a pose the search may take.
    bool allowed[4];
    fresh.clear();
    for (int p = 0; p < 4; ++p) {
      allowed[p] =
          params.yawAllowed(probe[p].yaw) && params.pivotAllowed(ev.frame().pivotWorld() + probe[p].translation);
      if (allowed[p] && !memo.find(probe[p])) fresh.push_back(probe[p]);
    }
    ev.evaluateSameYaw(fresh, features);
    for (size_t k = 0; k < fresh.size(); ++k) {
      GraspResult r;
      r.offset = fresh[k];
      r.features = features[k];
      r.cost = ev.cost(r.features);
      memo.put(fresh[k], r);
    }
    GraspResult best = current;
    for (int p = 0; p < 4; ++p) {
      if (!allowed[p]) continue;
      const GraspResult& r = *memo.find(probe[p], false);
      if (r.cost < best.cost - params.min_improvement) best = r;
    }
    if (best.cost < current.cost - params.min_improvement) {
      current = best;
      improved = true;
    }
  }
  return improved;
}

SearchOutcome search(GraspEvaluator& ev, SearchMode mode, const SearchParams& given, const ProgressCallback& progress) {
  // The caller's yaw window, narrowed to the approach turn allowed (max_approach_turn): its starts and probes.
  SearchParams params = given;
  std::tie(params.min_yaw, params.max_yaw) = approachYawWindow(ev.frame().intended(), given);
  SearchOutcome out;
  SearchProgress prog;
  const size_t evals_before = ev.evaluations();
  auto report = [&](SearchProgress::Stage stage, double best) {
    prog.stage = stage;
    prog.evaluations = ev.evaluations() - evals_before;
    if (std::isfinite(best) && !(best >= prog.best_cost)) prog.best_cost = best;
    if (progress && !progress(prog)) out.cancelled = true;
    return !out.cancelled;
  };

  const std::vector<PoseOffset> starts = startPoses(
      mode, ev.frame(), params,
      mode == SearchMode::kSinglePose ? std::vector<PoseOffset>() : faceStarts(ev.cloud(), ev.frame(), params));
  out.candidates = starts.size();
  if (mode == SearchMode::kSinglePose) {
    GraspResult r = evaluateResult(ev, starts.front());
    r.pose = ev.frame().pose(r.offset);
    r.viable = isViable(r.features, params) && params.pivotAllowed(ev.frame().pivotWorld()) &&
               holdsTheRegion(ev, r.offset, params);
    out.candidates_touching = r.features.touchesCloud() ? 1 : 0;
    out.results.push_back(r);
    out.evaluations = ev.evaluations() - evals_before;
    return out;
  }

  PoseMemo memo;
  std::vector<GraspResult> live;
  std::vector<double> live_yaws;  // each live result's start yaw
  // A global start slides along its approach (at most max_advance): touching nothing, to the first pose that touches;
  // with advance_into_target, on to the first whose target box holds a point, short of a collision or the table.
  const int advances =
      mode == SearchMode::kGlobal ? static_cast<int>(std::floor(params.max_advance / params.advance_step + 1e-9)) : 0;
  for (const PoseOffset& s : starts) {
    GraspResult r = memo.get(ev, s);
    const Eigen::Vector3d approach = ev.frame().pose(s).linear().col(0);
    const auto blocked = [](const GraspResult& g) {
      return g.features.collision_points > 0 || g.features.table_penetration > 0.0;
    };
    const auto slides = [&](const GraspResult& g) {
      return params.advance_into_target ? g.features.target_points == 0 && !blocked(g) : !g.features.touchesCloud();
    };
    for (int k = 1; k <= advances && slides(r); ++k) {
      PoseOffset moved = s;
      moved.translation += k * params.advance_step * approach;
      if (!params.pivotAllowed(ev.frame().pivotWorld() + moved.translation)) break;
      const GraspResult next = memo.get(ev, moved);
      if (params.advance_into_target && blocked(next)) {
        // The hand meets something (or the table) within this step: the start is the last pose short of it, in
        // translation steps (a fingertip 1 cm into a face is a pose whose descent backs off and loses the face), else
        // this one.
        GraspResult last = r;
        for (int j = 1; j * params.translation_step < params.advance_step - 1e-9; ++j) {
          PoseOffset fine = s;
          fine.translation += ((k - 1) * params.advance_step + j * params.translation_step) * approach;
          const GraspResult g = memo.get(ev, fine);
          if (blocked(g)) break;
          last = g;
        }
        r = last.features.touchesCloud() ? last : next;
        break;
      }
      r = next;
    }
    if (r.features.touchesCloud()) {
      live.push_back(r);
      live_yaws.push_back(s.yaw);
    }
  }
  out.candidates_touching = live.size();
  if (!report(SearchProgress::kCandidates, std::numeric_limits<double>::quiet_NaN())) return out;

  for (GraspResult& r : live) {
    for (int i = 0; i < params.coarse_steps; ++i) {
      if (!descentStep(ev, params, r, memo)) break;
    }
    if (!report(SearchProgress::kCoarse, r.cost)) return out;
  }
  // Priority queue of the coarse results: only p go on to the deep descent.
  live = deepCandidates(live, live_yaws, params);

  std::vector<GraspResult> done;
  for (GraspResult& r : live) {
    for (int i = 0; i < params.max_deep_steps; ++i) {
      if (!descentStep(ev, params, r, memo)) break;
      if (!report(SearchProgress::kDeep, r.cost)) return out;
    }
    r.pose = ev.frame().pose(r.offset);
    const bool viable_alone = isViable(r.features, params);
    r.viable = viable_alone && holdsTheRegion(ev, r.offset, params);
    if (viable_alone && !r.viable) ++out.outside_region;
    done.push_back(r);
    if (!report(SearchProgress::kDeep, r.cost)) return out;
  }
  std::sort(done.begin(), done.end(), [](const GraspResult& a, const GraspResult& b) { return a.cost < b.cost; });
  for (const GraspResult& r : done) {
    if (!r.viable) continue;
    const bool duplicate = std::any_of(out.results.begin(), out.results.end(), [&](const GraspResult& kept) {
      return samePose(kept.offset, r.offset, params);
    });
    if (!duplicate) out.results.push_back(r);
  }
  if (out.results.empty() && params.viable_fallback) {
    // The viable poses scored on the way, best first; the region test gathers points, so it runs in that order.
    std::vector<const GraspResult*> seen;
    for (const GraspResult& r : memo.results()) {
      if (isViable(r.features, params) && params.yawAllowed(r.offset.yaw) &&
          params.pivotAllowed(ev.frame().pivotWorld() + r.offset.translation)) {
        seen.push_back(&r);
      }
    }
    std::sort(seen.begin(), seen.end(), [](const GraspResult* a, const GraspResult* b) { return a->cost < b->cost; });
    for (const GraspResult* r : seen) {
      if (!holdsTheRegion(ev, r->offset, params)) continue;
      GraspResult kept = *r;
      kept.pose = ev.frame().pose(kept.offset);
      kept.viable = true;
      out.results.push_back(kept);
      out.fallback = true;
      break;
    }
  }
  out.evaluations = ev.evaluations() - evals_before;
  out.revisits = memo.hits();
  return out;
}

}  // namespace grasp_adjust

namespace grasp_adjust {
Region searchRegion(SearchMode mode, const PoseFrame& frame, const GripperModel& model, const SearchParams& params) {
  const int steps = mode == SearchMode::kSinglePose ? 0 : params.coarse_steps + params.max_deep_steps;
  // Each step moves at most two steps along each dimension; a global start may first slide max_advance along its
  // approach, and a face start's grid (faceStarts, made from the cropped cloud) lies up to face_radius aside.
  const double travel =
      2.0 * steps * params.translation_step +
      (mode == SearchMode::kGlobal ? params.max_advance + (params.face_yaws > 0 ? params.face_radius : 0.0) : 0.0);
  const double reach = model.radiusAbout(model.box(BoxId::kTarget).centre()) + travel + 1e-3;
  Region region;
  region.min.setConstant(std::numeric_limits<float>::infinity());
  region.max = -region.min;
  for (const PoseOffset& s : startPoses(mode, frame, params)) {
    const Eigen::Vector3f pivot = (frame.pivotWorld() + s.translation).cast<float>();
    const Eigen::Vector3f grow = Eigen::Vector3f::Constant(static_cast<float>(reach));
    region.min = region.min.cwiseMin(pivot - grow);
    region.max = region.max.cwiseMax(pivot + grow);
  }
  return region;
}
}  // namespace grasp_adjust
