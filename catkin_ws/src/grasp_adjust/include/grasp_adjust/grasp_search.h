/**
 * @file grasp_search.h
 * @brief Global and local grasp search (paper section 4, Algorithm 1).
 */
#pragma once

#include "grasp_adjust/grasp_evaluator.h"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace grasp_adjust {

enum class SearchMode { kGlobal = 0, kLocal = 1, kSinglePose = 2 };

/// Search parameters; defaults are the paper's (n = 2, t = 0.002 m, r = 0.05 rad, p <= 5, 25 steps, 5 x 5 grid of
/// 0.03 m cells at 0 and +-45 deg).
struct SearchParams {
  int grid_size = 5;                  ///< m: global grid is m x m start poses
  double grid_cell = 0.03;            ///< c, m
  double rotation_offset = M_PI / 4;  ///< rad, yaw offsets of the extra start poses (+-)
  int coarse_steps = 2;               ///< n
  int deep_candidates = 5;            ///< p
  /// Ours: the deep descent takes the best coarse result of every start yaw (0, +-rotation_offset) before it takes
  /// the others by cost, and never one that the coarse pass brought onto another's pose (duplicate_translation and
  /// duplicate_yaw). The coarse pass turns a pose by at most 2 n r (0.2 rad), so a start yaw whose minimum lies 30
  /// deg away still scores poorly after it, and the p best by cost can all come from one start yaw: measured on the
  /// upright tea box turned -16 deg, the five best were the +45 deg starts, whose descent ended on the box's corner
  /// (cost -16.5; the -45 deg starts reach the face, cost -24.7). false: the p best by cost, the paper's queue.
  bool deep_every_start_yaw = true;
  int max_deep_steps = 25;
  double translation_step = 0.002;  ///< t, m
  double rotation_step = 0.05;      ///< r, rad
  double min_improvement = 1e-9;    ///< a probe must lower the cost by more than this to be taken
  /// Viability of a result: at least this many points in the space box and in the target box, at most this many
  /// collision points, and no table penetration.
  unsigned min_space_points = 15;
  unsigned min_target_points = 1;
  unsigned max_collision_points = 0;
  /// Results closer than this (m and rad) to a better one are dropped as duplicates.
  double duplicate_translation = 0.002;
  double duplicate_yaw = 0.02;
  /// Ours: the yaw offsets (rad, about the world vertical, from the intended pose) a search may reach, [min_yaw,
  /// max_yaw]. Start yaws outside are moved to the nearer end and descent probes outside are not taken. The paper's
  /// search is unbounded (the default); a caller that knows which way an object must be squeezed narrows it: a
  /// lying bar squeezed 60 deg off its thin axis meets the pads at its corners and slides out along the pads
  /// (measured on generated piles: the eraser, pushed 4 cm out of the fingers).
  double min_yaw = -std::numeric_limits<double>::infinity();
  double max_yaw = std::numeric_limits<double>::infinity();
  /// True when @p yaw lies in [min_yaw, max_yaw].
  bool yawAllowed(double yaw) const { return yaw >= min_yaw && yaw <= max_yaw; }
  /// Ours: a global search that finds nothing viable may run once more on a grid centred on the object nearest the
  /// intended pivot (recentredIntended). The paper's 5 x 5 grid of 3 cm cells reaches 6 cm along each axis, so an
  /// object 10 cm off a fixed pregrasp sits at the grid's rim, where every start pose collides with it.
  bool recentre = true;
  /// m across the approach: radius of the mean shift that climbs from the point nearest the pivot to the middle of
  /// its object.
  double recentre_radius = 0.05;
  /// m: points farther than this behind the pivot along the approach (towards the camera) are not taken for objects.
  double recentre_depth = 0.05;
  /// m: only points this far above the table (when the cloud has one) are taken for objects.
  double recentre_height = 0.02;
  /// m: an object whose middle lies farther than this from the pivot (across the approach) is not re-centred on: it
  /// is another pregrasp's object, and at the rim of the gripper camera's view (about 30 cm from a top pregrasp's
  /// pivot) stereo gives phantoms that a closer look does not confirm. 0.2 m covers the basin experiment's grid.
  double recentre_max_shift = 0.2;
  /// Ours: a global start pose whose boxes hold no point slides forward along its own approach (Gx), advance_step
  /// at a time and at most max_advance, to the first pose that touches the cloud, as the hand would on its way in
  /// (with advance_into_target, further: see there).
  /// The paper's grid lies across the approach only, so an object whose near face lies just past the fingertips of
  /// the intended grasp is touched by no start pose: a side pregrasp's grasp ends 5 cm before the workspace centre,
  /// and the near face of the upright tea box there lies 0-1 cm past it (measured: 11 of 70 side trials found no
  /// viable grasp). 0 disables.
  double max_advance = 0.05;
  double advance_step = 0.01;  ///< m
  /// Ours: the slide goes on past the first pose that touches, to the first whose target box holds a point,
  /// unless the next step would put points in the palm or fingers. A start whose fingertips just reach a face
  /// holds points in its space box only and ranks below turned starts that reach the target box with the fingers
  /// on a corner (measured on the upright tea box turned 10-30 deg: the corner starts took the deep descent).
  /// A start that touches already slides too. The table stops the slide like a collision. false: the slide stops at
  /// the first touch.
  bool advance_into_target = true;
  /// Ours: at most this many start yaws more, squared with the walls the cloud shows within face_radius (m,
  /// horizontally) of the pivot (faceStarts); a yaw within duplicate_yaw of another start yaw adds nothing. The
  /// paper's start yaws lie 45 deg apart, and descent from one 15-30 deg off a box's walls ends on a corner as
  /// often as on a face (the tea box turned 22-30 deg: corner grasps at -42 deg with cost -11, the face-aligned
  /// pose scores -24). 0: the paper's start yaws only.
  int face_yaws = 2;
  double face_radius = 0.1;  ///< m, horizontally from the pivot: the walls that give face_yaws
  /// Ours: the box (working frame, m) the pivot, the grasp point between the fingertips, must stay in; the empty
  /// box (the default) bounds nothing, the paper's search. A caller that knows which object it wants keeps the grasp
  /// on it: in the paper's figure 7 a soup can stands before the tea box the side pregrasp is aimed at, and the
  /// unbounded search took the can (measured: 26 of 30 such trials). Start pivots outside move to the nearest point
  /// inside, a global start's slide stops at the edge, descent probes outside are not taken, and recentring looks
  /// at the points inside only.
  Eigen::AlignedBox3d pivot_region;
  /// Ours: with a pivot region, a result is viable only if at most this fraction of the points between its fingers
  /// (the space box) lie outside the region: the pivot inside the region does not keep the fingers off an object
  /// standing just before it (measured: the side tea box's soup can, its back 3 mm inside the region, lifted in 1
  /// of 30 obstacle trials, a 3.6 cm squeeze of its back in another).
  double max_outside_region = 0.25;
  /// Ours: rad, the most a result's approach (Gx) may turn from the intended one's, the direction the gripper camera
  /// looked along; the search narrows its yaw window to it (approachYawWindow). A top grasp's yaw turns no approach,
  /// so it bounds side grasps only. The camera sees an object's faces towards it and not its depth: a side grasp
  /// turned further approaches across that unseen depth, which the cost function takes for free space (measured on
  /// the tea box with the soup can before it: every obstacle trial whose grasp had turned 53-101 deg, 13 of 30,
  /// closed on a corner or on nothing, the box 13 cm long where the fingers open 9; the 17 that succeeded turned
  /// at most 48 deg). The paper's start yaws lie 45 deg off; pi: unbounded, the paper's search.
  double max_approach_turn = 50.0 * M_PI / 180.0;
  /// Ours: when no descent ends viable, the result is the lowest-cost viable pose the search scored on its way (a
  /// start, a step of its slide, a probe), if any. Collision is a soft term of the cost (a point costs 1, while the
  /// normals of 50 target points are worth up to -15), so descents from viable starts can all end a few points inside
  /// an object; viability is the hard test. Measured on a roll of tape lying flat, whose wall a grasp holds with one
  /// finger in its 7.6 cm hole: 3 of 10 positions in the simulator ended NO_VIABLE_GRASP, although 9 of 75 poses on a
  /// grid like the global one were viable when scored alone (score_grasp). false: the paper's search (the descents'
  /// ends only).
  bool viable_fallback = true;
  /// True when @p pivot (world) may be taken: the region is empty, or it holds the pivot.
  bool pivotAllowed(const Eigen::Vector3d& pivot) const {
    return pivot_region.isEmpty() || pivot_region.contains(pivot);
  }
};

/// One result pose.
struct GraspResult {
  PoseOffset offset;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_from_gripper
  Features features;
  double cost = 0;
  bool viable = false;
};

/// Progress report for feedback and preemption.
struct SearchProgress {
  enum Stage { kCandidates = 1, kCoarse = 2, kDeep = 3 } stage = kCandidates;
  size_t evaluations = 0;
  double best_cost = std::numeric_limits<double>::quiet_NaN();
};

/// Everything a search returns.
struct SearchOutcome {
  std::vector<GraspResult> results;  ///< viable poses, best first (SINGLE_POSE: the one pose, viable or not)
  size_t candidates = 0;             ///< start poses generated
  size_t candidates_touching = 0;    ///< start poses with points in some box
  size_t evaluations = 0;            ///< poses evaluated
  size_t revisits = 0;               ///< poses the descent asked for again, answered from the memo
  /// Descents that ended on a pose viable but for max_outside_region (more of its held points outside the pivot
  /// region than allowed): the count that tells a caller why an aimed search found nothing.
  size_t outside_region = 0;
  /// The one result is SearchParams::viable_fallback's: a pose scored on the way, no descent ended viable.
  bool fallback = false;
  bool cancelled = false;
};

/// Called between descent steps; return false to stop the search (preemption).
using ProgressCallback = std::function<bool(const SearchProgress&)>;

/// World directions (unit) spanned by the global grid: the two world axes across the approach Gx.
std::pair<Eigen::Vector3d, Eigen::Vector3d> gridAxes(const Eigen::Isometry3d& intended);

/// Start poses of a search, as offsets from the intended pose: the global grid (the local search: one pose) at the
/// yaws 0 and +-rotation_offset, then around each of @p face_starts (faceStarts) whose yaw is not one of these; a
/// local search takes only their yaws.
std::vector<PoseOffset> startPoses(SearchMode mode, const PoseFrame& frame, const SearchParams& params,
                                   const std::vector<PoseOffset>& face_starts = {});

/**
 * @brief Ours (SearchParams::face_yaws): start yaws that square the intended pose's Gy with the walls of the objects
 * near its pivot, each with the centre of its start grid. The yaws (rad, about world vertical, in [-pi/4, pi/4)) are
 * the peaks (at most face_yaws, each of at least min_space_points points, a further one of a quarter of the first's,
 * more than 10 deg apart) of the directions of the near-horizontal normals of the object points (recentredIntended's:
 * not behind the hand, not at the table) within face_radius of the pivot, modulo 90 deg: a box's walls are square to
 * each other, and Gy squared with a wall's normal is Gx squared with it too. The centre moves the grid across the
 * turned approach (horizontally) onto the middle of the peak's walls that face the hand, or of all of them. Empty
 * when Gy is steep or face_yaws is 0.
 */
std::vector<PoseOffset> faceStarts(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params);

/**
 * @brief Where a failed global search may try again (SearchParams::recentre): the intended pose moved across the
 * approach, in the plane of the global grid, to the middle of the object nearest the pivot: a mean shift of radius
 * recentre_radius (in that plane) from the nearest point; a window left with fewer than min_space_points points is
 * speckle and the next nearest point seeds again. Points more than recentre_depth behind the pivot along the
 * approach, and points less than recentre_height above the table, are left out. Nothing (false) when no object is
 * found, its middle lies within one grid cell of the pivot (the first grid already covered it), or farther than
 * recentre_max_shift from it.
 */
bool recentredIntended(const PreparedCloud& cloud, const PoseFrame& frame, const SearchParams& params,
                       Eigen::Isometry3d* moved);

/**
 * @brief The yaw window of @p params narrowed to the yaws that turn the intended approach (@p intended's Gx) by at most
 * max_approach_turn: |yaw| <= acos((cos(max_approach_turn) - gz^2) / (1 - gz^2)) for the approach's vertical part gz;
 * unbounded for a vertical approach or a turn of at least pi.
 */
std::pair<double, double> approachYawWindow(const Eigen::Isometry3d& intended, const SearchParams& params);

/// True when @p a and @p b are one pose for the search: within duplicate_translation (m) and duplicate_yaw (rad).
bool samePose(const PoseOffset& a, const PoseOffset& b, const SearchParams& params);

/**
 * @brief The coarse results that go on to the deep descent (at most deep_candidates, best first), given each one's
 * start yaw (@p start_yaws: one per result of @p coarse; otherwise the paper's queue): the p best by cost, or, with
 * deep_every_start_yaw, the best of every start yaw first and no duplicate.
 */
std::vector<GraspResult> deepCandidates(const std::vector<GraspResult>& coarse, const std::vector<double>& start_yaws,
                                        const SearchParams& params);

/// Validates parameters; empty if fine, otherwise the first problem.
std::string validate(const SearchParams& params);

/**
 * @brief Runs Algorithm 1: start poses, pruning of those touching no point, n coarse descent steps on each, then deep
 * descent of the best p, returning the viable results sorted by cost.
 */
SearchOutcome search(GraspEvaluator& evaluator, SearchMode mode, const SearchParams& params,
                     const ProgressCallback& progress = {});

/**
 * @brief Results of the poses already scored in one search. Coordinate descent revisits poses (the probes of a
 * dimension whose neighbours did not move, and global start poses that converge on the same 2 mm lattice), and a
 * pose's features cannot change within a search, so a revisit costs a lookup instead of an evaluation. Keys are the
 * offset rounded to 1 nm and 1 nrad, far below the step sizes, so float rounding along different paths to the same
 * pose still meets.
 */
class PoseMemo {
 public:
  /// The result at @p s, evaluated on the first request.
  const GraspResult& get(GraspEvaluator& evaluator, const PoseOffset& s);
  /// The stored result at @p s, or nullptr; a hit counts as a revisit unless @p count_revisit is false.
  const GraspResult* find(const PoseOffset& s, bool count_revisit = true);
  /// Stores the result at @p s.
  const GraspResult& put(const PoseOffset& s, const GraspResult& r);
  size_t hits() const { return hits_; }
  /// Every stored result, in the order stored.
  const std::deque<GraspResult>& results() const { return results_; }

 private:
  using Key = std::array<long long, 4>;
  static Key keyOf(const PoseOffset& s);
  static size_t hashOf(const Key& k);
  /// Slot of @p k in slots_: its entry, or the empty slot where it belongs.
  size_t slotOf(const Key& k) const;
  void grow();
  // Open addressing over indices into results_ (a deque: put() does not move what find() returned). A global search
  // stores about 2500 results; std::unordered_map's node per result and its rehashing cost 10 % of that search.
  std::vector<int32_t> slots_;  // -1 or an index into keys_ and results_; size a power of two, at most half full
  std::vector<Key> keys_;
  std::deque<GraspResult> results_;
  size_t hits_ = 0;
};

/// One coordinate-descent step from @p current: each dimension (x, y, z, yaw) in turn, the probes at +-1 and
/// +-2 steps, keeping the best. Returns true if the cost went down.
bool descentStep(GraspEvaluator& evaluator, const SearchParams& params, GraspResult& current, PoseMemo& memo);

/// Whether a result passes the viability test of @p params.
bool isViable(const Features& f, const SearchParams& params);

}  // namespace grasp_adjust

namespace grasp_adjust {
/**
 * @brief World region that any box of the model can reach during a search: the start pivots grown by the model's
 * radius about the pivot plus the longest descent travel. Points outside it cannot change a result, so cropping
 * to it is exact.
 */
Region searchRegion(SearchMode mode, const PoseFrame& frame, const GripperModel& model, const SearchParams& params);
}  // namespace grasp_adjust
