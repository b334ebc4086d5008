#include "grasp_adjust/grasp_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

std::vector<PoseOffset> startPoses(SearchMode mode, const PoseFrame& frame, const SearchParams& params) {
  std::vector<PoseOffset> out;
  if (mode == SearchMode::kSinglePose) {
    out.emplace_back();
    return out;
  }
  // The start yaws, moved into the allowed window; two that land on the same end are one start yaw.
  std::vector<double> yaws;
  for (const double yaw : {0.0, params.rotation_offset, -params.rotation_offset}) {
    const double clamped = std::min(std::max(yaw, params.min_yaw), params.max_yaw);
    if (std::find(yaws.begin(), yaws.end(), clamped) == yaws.end()) yaws.push_back(clamped);
  }
  if (mode == SearchMode::kLocal) {
    for (double yaw : yaws) {
      PoseOffset s;
      s.yaw = yaw;
      out.push_back(s);
    }
  } else {
    const auto axes = gridAxes(frame.intended());
    const double half = 0.5 * (params.grid_size - 1);
    for (int i = 0; i < params.grid_size; ++i) {
      for (int j = 0; j < params.grid_size; ++j) {
        for (double yaw : yaws) {
          PoseOffset s;
          s.translation = (i - half) * params.grid_cell * axes.first + (j - half) * params.grid_cell * axes.second;
          s.yaw = yaw;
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

bool recentredIntended(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params,
                       Eigen::Isometry3d* moved) {
  const auto axes = gridAxes(frame.intended());
  const Eigen::Vector3f a1 = axes.first.cast<float>(), a2 = axes.second.cast<float>();
  const Eigen::Vector3f pivot = frame.pivotWorld().cast<float>();
  // Points more than recentre_depth behind the pivot along the approach lie between it and the camera, where the
  // objects to grasp are not, but the stereo mismatches at the edges of the hand's own fingers are.
  const Eigen::Vector3f approach = frame.intended().linear().col(0).cast<float>();
  const float depth = static_cast<float>(params.recentre_depth);
  // And only what rises recentre_height above the table is an object: the table's own stereo noise, seen at a
  // grazing angle near its edge, lies within a centimetre of it.
  const float low = cloud.hasTable() ? static_cast<float>(cloud.tableHeight() + params.recentre_height)
                                     : -std::numeric_limits<float>::infinity();
  std::vector<Eigen::Vector2f> q;  // points in the grid plane, relative to the pivot
  q.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud.points()) {
    if ((p - pivot).dot(approach) < -depth || p.z() < low) continue;
    if (!params.pivotAllowed(p.cast<double>())) continue;  // another object than the one the caller wants
    q.emplace_back((p - pivot).dot(a1), (p - pivot).dot(a2));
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
  if (!p.pivot_region.isEmpty() && !(p.pivot_region.min().allFinite() && p.pivot_region.max().allFinite()))
    return "pivot_region must have finite corners";
  return {};
}

bool isViable(const Features& f, const SearchParams& params) {
  return f.space_points >= params.min_space_points && f.target_points >= params.min_target_points &&
         f.collision_points <= params.max_collision_points && f.table_penetration <= 0.0;
}

namespace {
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

SearchOutcome search(GraspEvaluator& ev, SearchMode mode, const SearchParams& params,
                     const ProgressCallback& progress) {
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

  const std::vector<PoseOffset> starts = startPoses(mode, ev.frame(), params);
  out.candidates = starts.size();
  if (mode == SearchMode::kSinglePose) {
    GraspResult r = evaluateResult(ev, starts.front());
    r.pose = ev.frame().pose(r.offset);
    r.viable = isViable(r.features, params) && params.pivotAllowed(ev.frame().pivotWorld());
    out.candidates_touching = r.features.touchesCloud() ? 1 : 0;
    out.results.push_back(r);
    out.evaluations = ev.evaluations() - evals_before;
    return out;
  }

  PoseMemo memo;
  std::vector<GraspResult> live;
  // A global start touching nothing slides along its approach to the first pose that touches (max_advance).
  const int advances =
      mode == SearchMode::kGlobal ? static_cast<int>(std::floor(params.max_advance / params.advance_step + 1e-9)) : 0;
  for (const PoseOffset& s : starts) {
    const GraspResult* r = &memo.get(ev, s);
    const Eigen::Vector3d approach = ev.frame().pose(s).linear().col(0);
    for (int k = 1; k <= advances && !r->features.touchesCloud(); ++k) {
      PoseOffset moved = s;
      moved.translation += k * params.advance_step * approach;
      if (!params.pivotAllowed(ev.frame().pivotWorld() + moved.translation)) break;
      r = &memo.get(ev, moved);
    }
    if (r->features.touchesCloud()) live.push_back(*r);
  }
  out.candidates_touching = live.size();
  if (!report(SearchProgress::kCandidates, std::numeric_limits<double>::quiet_NaN())) return out;

  for (GraspResult& r : live) {
    for (int i = 0; i < params.coarse_steps; ++i) {
      if (!descentStep(ev, params, r, memo)) break;
    }
    if (!report(SearchProgress::kCoarse, r.cost)) return out;
  }
  // Priority queue of the coarse results: only the best p go on to the deep descent.
  std::sort(live.begin(), live.end(), [](const GraspResult& a, const GraspResult& b) { return a.cost < b.cost; });
  if (live.size() > static_cast<size_t>(params.deep_candidates)) live.resize(params.deep_candidates);

  std::vector<GraspResult> done;
  for (GraspResult& r : live) {
    for (int i = 0; i < params.max_deep_steps; ++i) {
      if (!descentStep(ev, params, r, memo)) break;
      if (!report(SearchProgress::kDeep, r.cost)) return out;
    }
    r.pose = ev.frame().pose(r.offset);
    r.viable = isViable(r.features, params);
    done.push_back(r);
    if (!report(SearchProgress::kDeep, r.cost)) return out;
  }
  std::sort(done.begin(), done.end(), [](const GraspResult& a, const GraspResult& b) { return a.cost < b.cost; });
  for (const GraspResult& r : done) {
    if (!r.viable) continue;
    const bool duplicate = std::any_of(out.results.begin(), out.results.end(), [&](const GraspResult& kept) {
      return (kept.offset.translation - r.offset.translation).norm() < params.duplicate_translation &&
             std::abs(std::remainder(kept.offset.yaw - r.offset.yaw, 2 * M_PI)) < params.duplicate_yaw;
    });
    if (!duplicate) out.results.push_back(r);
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
  // approach.
  const double travel =
      2.0 * steps * params.translation_step + (mode == SearchMode::kGlobal ? params.max_advance : 0.0);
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
