#include "grasp_adjust/grasp_search.h"

#include "synthetic_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

using namespace grasp_adjust;
using grasp_adjust::testing::boxOnTable;
using grasp_adjust::testing::cylinderOnTable;
using grasp_adjust::testing::Scene;
using grasp_adjust::testing::sideGrasp;
using grasp_adjust::testing::topGrasp;

namespace {

const Eigen::Vector3d kPivotG(0.16, 0, 0);  // target box centre

struct SearchRun {
  SearchOutcome outcome;
  PreparedCloud::Ptr cloud;
};

/// Renders the scene from a camera at the gripper origin looking along Gx (as the gripper camera does), prepares the
/// cloud and runs a search.
SearchRun runSearch(const Scene& scene, const Eigen::Isometry3d& intended, SearchMode mode,
                    const SearchParams& params = SearchParams()) {
  const GripperModel model;
  const PoseFrame frame(intended, kPivotG);
  const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt(
      intended.translation(), intended * Eigen::Vector3d(1, 0, 0), intended.linear().col(1));
  const auto sensor = grasp_adjust::testing::renderCloud(scene, camera, 320, 240, 160.0, 1.0, 0.0005, 5);
  SearchRun run;
  run.cloud = prepareCloud(sensor, camera.cast<float>(), PrepareParams(), scene.has_table, scene.table_height,
                           searchRegion(mode, frame, model, params));
  GraspEvaluator ev(model, run.cloud, frame, EvaluationParams());
  run.outcome = search(ev, mode, params);
  return run;
}

double yawOfGy(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 1), pose.linear()(0, 1)); }

/// Angle between two grasp yaws, folding the gripper's 180-degree symmetry.
double yawError(double a, double b) { return std::abs(std::remainder(a - b, M_PI)); }

}  // namespace

TEST(Search, StartPosesFollowThePaper) {
  const PoseFrame top(topGrasp({0, 0, 0.1}, 0), kPivotG);
  const SearchParams p;
  EXPECT_EQ(startPoses(SearchMode::kLocal, top, p).size(), 3u);
  const auto global = startPoses(SearchMode::kGlobal, top, p);
  ASSERT_EQ(global.size(), 75u);
  double max_xy = 0;
  for (const auto& s : global) {
    EXPECT_NEAR(s.translation.z(), 0.0, 1e-12);  // top grasp: grid on the table plane
    max_xy = std::max(max_xy, s.translation.head<2>().cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(max_xy, 0.06, 1e-12);
  // Side grasp along +x: the grid spans world y and z.
  const PoseFrame side(sideGrasp({0, 0, 0.05}, 0), kPivotG);
  for (const auto& s : startPoses(SearchMode::kGlobal, side, p)) EXPECT_NEAR(s.translation.x(), 0.0, 1e-12);
  EXPECT_EQ(startPoses(SearchMode::kSinglePose, side, p).size(), 1u);
  // Face yaws add a start yaw each, unless one is (nearly) a start yaw already.
  PoseOffset face;
  face.yaw = 0.3;
  face.translation = Eigen::Vector3d(0, 0.01, 0);
  PoseOffset near_zero;
  near_zero.yaw = p.duplicate_yaw / 2;
  PoseOffset at_offset;
  at_offset.yaw = -M_PI / 4;
  const auto more = startPoses(SearchMode::kGlobal, side, p, {face, near_zero, at_offset});
  EXPECT_EQ(more.size(), 100u);
  size_t faced = 0;
  for (const PoseOffset& s : more) {
    if (s.yaw != 0.3) continue;
    ++faced;
    EXPECT_LE(std::abs(s.translation.y() - 0.01), 0.06 + 1e-12);  // the grid around the face start's centre
  }
  EXPECT_EQ(faced, 25u);
  const auto local = startPoses(SearchMode::kLocal, side, p, {face});
  ASSERT_EQ(local.size(), 4u);
  EXPECT_EQ(local.back().yaw, 0.3);
  EXPECT_TRUE(local.back().translation.isZero());  // a local search stays at the intended pose
  EXPECT_EQ(startPoses(SearchMode::kSinglePose, side, p, {face}).size(), 1u);
  EXPECT_TRUE(validate(p).empty());
  SearchParams bad = p;
  bad.translation_step = 0;
  EXPECT_FALSE(validate(bad).empty());
}

TEST(Search, LocalSearchCentresOnOffsetBox) {
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.0, Eigen::Vector3d(0.055, 0.05, 0.08)));
  // Fingers close along world x (Gy = +x); the intended grasp is 1 cm off across the fingers.
  const Eigen::Isometry3d intended = topGrasp({0.01, 0.0, 0.07}, 0.0);
  const SearchRun run = runSearch(scene, intended, SearchMode::kLocal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  const Eigen::Vector3d pivot = best.pose * kPivotG;
  EXPECT_LT(std::abs(pivot.x()), 0.002) << "pivot " << pivot.transpose();
  EXPECT_EQ(best.features.collision_points, 0u);
  EXPECT_GT(best.features.target_points, 20u);
  EXPECT_LT(yawError(yawOfGy(best.pose), 0.0), 0.06);
}

TEST(Search, TopGraspTurnsUntilFingersClearRotatedBox) {
  Scene scene;
  const double box_yaw = 30.0 * M_PI / 180.0;
  // 7.5 cm wide: at the intended yaw (30 deg off) the fingers hit the top face, aligned they clear it.
  scene.shapes.push_back(boxOnTable(0.0, 0.0, box_yaw, Eigen::Vector3d(0.075, 0.12, 0.08)));
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.07}, 0.0);
  {
    const SearchRun single = runSearch(scene, intended, SearchMode::kSinglePose);
    ASSERT_GT(single.outcome.results[0].features.collision_points, 0u) << "the test must start in collision";
  }
  const SearchRun run = runSearch(scene, intended, SearchMode::kLocal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  EXPECT_EQ(best.features.collision_points, 0u);
  // Collision-free yaws of this box lie within 16 deg of its axis. Closer alignment rests on the symmetry feature
  // alone, which point-count noise of the sampled cloud outweighs at the paper's weights (see README).
  EXPECT_LT(yawError(yawOfGy(best.pose), box_yaw), 16.0 * M_PI / 180.0)
      << "yaw " << yawOfGy(best.pose) * 180 / M_PI << " deg";
}

TEST(Search, YawWindowBoundsStartPosesAndDescent) {
  const PoseFrame top(topGrasp({0, 0, 0.1}, 0), kPivotG);
  SearchParams p;
  p.min_yaw = -0.2;
  p.max_yaw = 0.3;
  EXPECT_TRUE(validate(p).empty());
  std::vector<double> yaws;
  for (const PoseOffset& s : startPoses(SearchMode::kLocal, top, p)) yaws.push_back(s.yaw);
  EXPECT_EQ(yaws, (std::vector<double>{0.0, 0.3, -0.2}));  // +-45 deg moved to the window's ends
  EXPECT_EQ(startPoses(SearchMode::kGlobal, top, p).size(), 75u);
  p.max_yaw = -0.2;
  EXPECT_EQ(startPoses(SearchMode::kLocal, top, p).size(), 1u);  // a window of one yaw: one start per position
  p.max_yaw = -0.3;
  EXPECT_FALSE(validate(p).empty());

  // The box of TopGraspTurnsUntilFingersClearRotatedBox, turned 30 deg: unbounded, the search turns the hand to it;
  // bounded to +-10 deg, no pose it takes lies outside, whatever that costs.
  Scene scene;
  const double box_yaw = 30.0 * M_PI / 180.0;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, box_yaw, Eigen::Vector3d(0.075, 0.12, 0.08)));
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.07}, 0.0);
  const SearchRun free_run = runSearch(scene, intended, SearchMode::kGlobal);
  ASSERT_FALSE(free_run.outcome.results.empty());
  ASSERT_GT(std::abs(free_run.outcome.results.front().offset.yaw), 0.2) << "the test needs a turn beyond the window";
  SearchParams bounded;
  bounded.min_yaw = -0.17;
  bounded.max_yaw = 0.17;
  const SearchRun run = runSearch(scene, intended, SearchMode::kGlobal, bounded);
  for (const GraspResult& r : run.outcome.results) {
    EXPECT_GE(r.offset.yaw, bounded.min_yaw - 1e-12);
    EXPECT_LE(r.offset.yaw, bounded.max_yaw + 1e-12);
    EXPECT_LE(yawError(yawOfGy(r.pose), 0.0), 0.17 + 1e-9);
  }
}

TEST(Search, LocalSearchAlignsSideGraspToBoxRotated30Degrees) {
  // The paper's side experiment: an upright box, narrow side towards the gripper, turned 30 deg. The normals
  // feature rewards the front face only when it faces the hand squarely.
  const double box_yaw = 30.0 * M_PI / 180.0;
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, box_yaw, Eigen::Vector3d(0.12, 0.06, 0.14)));
  Eigen::Vector3d pivot = Eigen::AngleAxisd(box_yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(-0.054, 0, 0);
  pivot.z() = 0.08;
  const SearchRun run = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kLocal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  const Eigen::Vector3d gx = best.pose.linear().col(0);
  const double heading = std::atan2(gx.y(), gx.x());
  EXPECT_LT(yawError(heading, box_yaw), 3.0 * M_PI / 180.0) << "heading " << heading * 180 / M_PI << " deg";
  EXPECT_EQ(best.features.collision_points, 0u);
  EXPECT_GT(best.features.target_points, 50u);
}

TEST(Search, FaceYawsSquareGyWithTheWallsNearThePivot) {
  const GripperModel model;
  const Eigen::Vector3d box_size(0.13, 0.075, 0.16);
  const auto facesOf = [&](const Scene& scene, const Eigen::Isometry3d& intended, const SearchParams& params) {
    const PoseFrame frame(intended, kPivotG);
    const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt(
        intended.translation(), intended * Eigen::Vector3d(1, 0, 0), intended.linear().col(1));
    const auto sensor = grasp_adjust::testing::renderCloud(scene, camera, 320, 240, 160.0, 1.0, 0.0005, 5);
    const auto cloud = prepareCloud(sensor, camera.cast<float>(), PrepareParams(), scene.has_table, scene.table_height,
                                    searchRegion(SearchMode::kGlobal, frame, model, params));
    std::vector<double> yaws;
    for (const PoseOffset& f : faceStarts(*cloud, frame, params)) yaws.push_back(f.yaw);
    return yaws;
  };
  const SearchParams params;
  for (const double deg : {-28.0, -12.0, 17.0, 65.0}) {
    // An upright box before a side pregrasp heading along +x (Gy along +y): Gy squares with its walls at the box's
    // yaw modulo 90 deg, folded to [-45, 45).
    Scene scene;
    scene.shapes.push_back(boxOnTable(0.0, 0.0, deg * M_PI / 180, box_size));
    const Eigen::Vector3d pivot(-0.11, 0.0, 0.06);
    const auto yaws = facesOf(scene, sideGrasp(pivot, 0.0), params);
    ASSERT_FALSE(yaws.empty()) << deg;
    const double expected = std::remainder(deg * M_PI / 180, M_PI / 2);
    EXPECT_LT(std::abs(std::remainder(yaws.front() - expected, M_PI / 2)), 2.0 * M_PI / 180)
        << deg << " deg: " << yaws.front() * 180 / M_PI;
    EXPECT_GE(yaws.front(), -M_PI / 4);
    EXPECT_LT(yaws.front(), M_PI / 4);
  }
  // Two boxes at different yaws, both near the pivot: one yaw each (in either order: each shows about as much wall).
  Scene two;
  two.shapes.push_back(boxOnTable(0.0, -0.06, 20 * M_PI / 180, box_size));
  two.shapes.push_back(boxOnTable(0.0, 0.05, -30 * M_PI / 180, Eigen::Vector3d(0.05, 0.05, 0.16)));
  const auto both = facesOf(two, sideGrasp(Eigen::Vector3d(-0.09, 0.0, 0.06), 0.0), params);
  ASSERT_EQ(both.size(), 2u);
  std::vector<double> degs{both[0] * 180 / M_PI, both[1] * 180 / M_PI};
  std::sort(degs.begin(), degs.end());
  EXPECT_NEAR(degs[0], -30.0, 2.0);
  EXPECT_NEAR(degs[1], 20.0, 2.0);
  // One box alone: its edges' normals make no second yaw.
  for (const double deg : {-28.0, 17.0}) {
    Scene one;
    one.shapes.push_back(boxOnTable(0.0, 0.0, deg * M_PI / 180, box_size));
    EXPECT_EQ(facesOf(one, sideGrasp(Eigen::Vector3d(-0.11, 0.0, 0.06), 0.0), params).size(), 1u) << deg;
  }
  // Nothing: a steep Gy (no yaw about the vertical squares it), face_yaws 0, or the walls farther than face_radius.
  Scene box;
  box.shapes.push_back(boxOnTable(0.0, 0.0, 0.3, box_size));
  const Eigen::Isometry3d steep =
      sideGrasp(Eigen::Vector3d(-0.11, 0.0, 0.06), 0.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(facesOf(box, steep, params).empty());
  SearchParams off = params;
  off.face_yaws = 0;
  EXPECT_TRUE(facesOf(box, sideGrasp(Eigen::Vector3d(-0.11, 0.0, 0.06), 0.0), off).empty());
  SearchParams near = params;
  near.face_radius = 0.02;
  EXPECT_TRUE(facesOf(box, sideGrasp(Eigen::Vector3d(-0.14, 0.0, 0.06), 0.0), near).empty());
  // min_space_points 0 (allowed): a top grasp, whose approach faces no wall, still gets finite starts, and every face
  // start's grid, with the hand about it and the descent's travel, lies in the cropped region (the crop is made
  // before the face starts): here the box stands 7 cm aside, its walls within a wider face_radius.
  SearchParams any = params;
  any.min_space_points = 0;
  any.face_radius = 0.3;
  Scene aside;
  aside.shapes.push_back(boxOnTable(0.0, 0.12, 0.3, box_size));
  for (const Eigen::Isometry3d& intended :
       {topGrasp({-0.1, 0.0, 0.2}, 0.0), sideGrasp(Eigen::Vector3d(-0.11, 0.0, 0.06), 0.0)}) {
    const PoseFrame frame(intended, kPivotG);
    const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt(
        intended.translation(), intended * Eigen::Vector3d(1, 0, 0), intended.linear().col(1));
    const auto sensor = grasp_adjust::testing::renderCloud(aside, camera, 320, 240, 160.0, 1.0, 0.0005, 5);
    const Region region = searchRegion(SearchMode::kGlobal, frame, model, any);
    const auto cloud =
        prepareCloud(sensor, camera.cast<float>(), PrepareParams(), aside.has_table, aside.table_height, region);
    const auto faces = faceStarts(*cloud, frame, any);
    ASSERT_FALSE(faces.empty()) << intended.translation().transpose();
    const float reach = static_cast<float>(model.radiusAbout(model.box(BoxId::kTarget).centre()) +
                                           2.0 * (any.coarse_steps + any.max_deep_steps) * any.translation_step);
    for (const PoseOffset& s : startPoses(SearchMode::kGlobal, frame, any, faces)) {
      ASSERT_TRUE(s.translation.allFinite());
      const Eigen::Vector3f pivot = (frame.pivotWorld() + s.translation).cast<float>();
      EXPECT_TRUE((pivot.array() - reach >= region.min.array()).all() &&
                  (pivot.array() + reach <= region.max.array()).all())
          << s.translation.transpose();
    }
  }
  SearchParams bad = params;
  bad.face_yaws = -1;
  EXPECT_FALSE(validate(bad).empty());
  bad = params;
  bad.face_radius = 0.0;
  EXPECT_FALSE(validate(bad).empty());
}

TEST(Search, ApproachTurnBoundsSideGraspsOnly) {
  SearchParams params;
  const auto side = approachYawWindow(sideGrasp(Eigen::Vector3d(0, 0, 0.1), 0.3), params);
  EXPECT_NEAR(side.first, -params.max_approach_turn, 1e-9);
  EXPECT_NEAR(side.second, params.max_approach_turn, 1e-9);
  const auto top = approachYawWindow(topGrasp({0, 0, 0.1}, 0.3), params);
  EXPECT_TRUE(std::isinf(top.first) && std::isinf(top.second));
  // An approach tilted 30 deg down: a yaw psi turns it by acos(0.75 cos(psi) + 0.25), so 50 deg needs more yaw.
  const Eigen::Isometry3d tilted =
      sideGrasp(Eigen::Vector3d(0, 0, 0.1), 0.0) * Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitY());
  const double psi = approachYawWindow(tilted, params).second;
  EXPECT_NEAR(std::acos(0.75 * std::cos(psi) + 0.25), params.max_approach_turn, 1e-9);
  params.min_yaw = -0.1;  // the caller's window stays where it is narrower
  EXPECT_DOUBLE_EQ(approachYawWindow(sideGrasp(Eigen::Vector3d(0, 0, 0.1), 0.0), params).first, -0.1);
  params.max_approach_turn = 3.1416;
  EXPECT_TRUE(validate(params).empty());
  EXPECT_TRUE(std::isinf(approachYawWindow(sideGrasp(Eigen::Vector3d(0, 0, 0.1), 0.0), params).second));
  params.max_approach_turn = 0.0;
  EXPECT_FALSE(validate(params).empty());

  // An upright box showing the hand its 13 cm long face, turned 75 deg: its 6 cm lie across a turn the camera saw
  // none of the depth of. Bounded, no result turns past 50 deg; unbounded (the paper), one does (measured: 53.6 deg,
  // the third best; the check that this scene tests anything).
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 75 * M_PI / 180, Eigen::Vector3d(0.13, 0.06, 0.14)));
  const Eigen::Isometry3d intended = sideGrasp(Eigen::Vector3d(-0.05, 0.0, 0.08), 0.0);
  const SearchRun bounded = runSearch(scene, intended, SearchMode::kGlobal);
  for (const GraspResult& r : bounded.outcome.results)
    EXPECT_LE(std::abs(r.offset.yaw), 50 * M_PI / 180 + 1e-9) << r.offset.yaw * 180 / M_PI;
  SearchParams paper;
  paper.max_approach_turn = M_PI;
  const SearchRun unbounded = runSearch(scene, intended, SearchMode::kGlobal, paper);
  ASSERT_FALSE(unbounded.outcome.results.empty());
  EXPECT_TRUE(std::any_of(unbounded.outcome.results.begin(), unbounded.outcome.results.end(),
                          [](const GraspResult& r) { return std::abs(r.offset.yaw) > 50 * M_PI / 180; }));
}

TEST(Search, DeepCandidatesTakeTheBestOfEveryStartYawFirst) {
  // Coarse results: four from the +45 deg starts, all better than the best of the 0 and -45 deg starts.
  std::vector<GraspResult> coarse;
  std::vector<double> start_yaws;
  const auto add = [&](double cost, double start_yaw, double x, double yaw) {
    GraspResult r;
    r.cost = cost;
    r.offset.translation.x() = x;
    r.offset.yaw = yaw;
    coarse.push_back(r);
    start_yaws.push_back(start_yaw);
  };
  add(-10, M_PI / 4, 0.00, 0.7);
  add(-9, M_PI / 4, 0.03, 0.7);
  add(-9.5, M_PI / 4, 0.0005, 0.7);  // the coarse pass brought it onto the first: a duplicate
  add(-8, M_PI / 4, 0.06, 0.7);
  add(-7, M_PI / 4, 0.09, 0.7);
  add(-3, 0.0, 0.00, 0.0);
  add(-2, -M_PI / 4, 0.00, -0.6);
  add(-1, -M_PI / 4, 0.03, -0.6);
  SearchParams params;
  params.deep_candidates = 4;
  const auto costs = [](const std::vector<GraspResult>& v) {
    std::vector<double> c;
    for (const GraspResult& r : v) c.push_back(r.cost);
    return c;
  };
  EXPECT_EQ(costs(deepCandidates(coarse, start_yaws, params)), (std::vector<double>{-10, -9, -3, -2}));
  params.deep_candidates = 6;
  EXPECT_EQ(costs(deepCandidates(coarse, start_yaws, params)), (std::vector<double>{-10, -9, -8, -7, -3, -2}));
  params.deep_candidates = 2;  // fewer slots than start yaws: the best start yaws' bests
  EXPECT_EQ(costs(deepCandidates(coarse, start_yaws, params)), (std::vector<double>{-10, -3}));
  params.deep_every_start_yaw = false;  // the paper's queue: the p best by cost
  params.deep_candidates = 4;
  EXPECT_EQ(costs(deepCandidates(coarse, start_yaws, params)), (std::vector<double>{-10, -9.5, -9, -8}));
  EXPECT_TRUE(deepCandidates({}, {}, params).empty());
}

TEST(Search, GlobalSearchSquaresASideGraspWithAnUprightBoxTurnedUpTo30Degrees) {
  // The paper's side tea box experiment from the fixed side pregrasp (the grasp 2.5 cm short of the near face), the
  // box turned -30..30 deg. The paper's search often ends on a corner, 40-70 deg off the box; ours (face starts,
  // every start yaw in the deep descent, the slide into the target box) squares the hand with the box every time.
  const GripperModel model;
  const double fingertips_past_pivot = model.box(BoxId::kSpace).max.x() - kPivotG.x();
  const Eigen::Vector3d pivot(-0.065 - 0.025 - fingertips_past_pivot, 0.0, 0.06);
  SearchParams paper;
  paper.deep_every_start_yaw = false;
  paper.advance_into_target = false;
  paper.face_yaws = 0;
  int paper_corners = 0;
  for (double deg = -30; deg <= 30; deg += 2) {
    const double box_yaw = deg * M_PI / 180;
    Scene scene;
    scene.shapes.push_back(boxOnTable(0.0, 0.0, box_yaw, Eigen::Vector3d(0.13, 0.075, 0.16)));
    const auto headingError = [&](const SearchRun& run) {
      const Eigen::Vector3d gx = run.outcome.results.front().pose.linear().col(0);
      return std::abs(std::atan2(gx.y(), gx.x()) - box_yaw) * 180 / M_PI;
    };
    const SearchRun ours = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal);
    ASSERT_FALSE(ours.outcome.results.empty()) << deg;
    EXPECT_LT(headingError(ours), 7.0) << deg << " deg";
    const GraspResult& best = ours.outcome.results.front();
    EXPECT_EQ(best.features.collision_points, 0u);
    EXPECT_GT(best.features.target_points, 30u) << deg;
    const SearchRun theirs = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal, paper);
    if (theirs.outcome.results.empty() || headingError(theirs) > 20.0) ++paper_corners;
  }
  EXPECT_GE(paper_corners, 15) << "the paper's search must miss often for this test to show anything";
}

TEST(Search, ObstacleBesideObjectPushesPoseAway) {
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.0, Eigen::Vector3d(0.05, 0.10, 0.08)));
  // A can lower than the box, under the finger on the -x side (the fingers close along world x): the paper's
  // figure 7 case, where the hand must rise or shift to clear it.
  scene.shapes.push_back(cylinderOnTable(-0.085, 0.0, 0.066, 0.06));
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.07}, 0.0);
  {
    const SearchRun single = runSearch(scene, intended, SearchMode::kSinglePose);
    ASSERT_EQ(single.outcome.results.size(), 1u);
    ASSERT_GT(single.outcome.results[0].features.collision_points, 0u) << "the test must start in collision";
  }
  const SearchRun run = runSearch(scene, intended, SearchMode::kLocal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  EXPECT_EQ(best.features.collision_points, 0u);
  EXPECT_GT(best.features.target_points, 10u);
  const Eigen::Vector3d pivot = best.pose * kPivotG;
  EXPECT_GT((pivot - Eigen::Vector3d(0.0, 0.0, 0.07)).norm(), 0.005) << pivot.transpose();
}

TEST(Search, PoseNearTableIsLiftedClear) {
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.0, Eigen::Vector3d(0.05, 0.08, 0.035)));
  // Fingertips (0.025 beyond the pivot) 1 cm below the table.
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.015}, 0.0);
  const SearchRun single = runSearch(scene, intended, SearchMode::kSinglePose);
  ASSERT_GT(single.outcome.results[0].features.table_penetration, 0.005);
  const SearchRun run = runSearch(scene, intended, SearchMode::kLocal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  EXPECT_EQ(best.features.table_penetration, 0.0);
  EXPECT_GT((best.pose * kPivotG).z(), 0.015 + 0.009);
  EXPECT_EQ(best.features.collision_points, 0u);
}

TEST(Search, GlobalSearchFindsObjectSixCentimetresAway) {
  Scene scene;
  scene.shapes.push_back(cylinderOnTable(0.06, 0.0, 0.066, 0.10));
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.09}, 0.0);
  const SearchRun run = runSearch(scene, intended, SearchMode::kGlobal);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  const Eigen::Vector3d pivot = best.pose * kPivotG;
  // The grasp point is on the can (within its radius of the axis) with the can top in the hand.
  EXPECT_LT((pivot.head<2>() - Eigen::Vector2d(0.06, 0.0)).norm(), 0.033) << pivot.transpose();
  EXPECT_GT(best.features.target_points, 20u);
  EXPECT_EQ(best.features.collision_points, 0u);

  EXPECT_GT(run.outcome.candidates, 70u);
  EXPECT_LT(run.outcome.candidates_touching, run.outcome.candidates);  // pruning dropped empty start poses
  // The sorted list is sorted.
  for (size_t i = 1; i < run.outcome.results.size(); ++i) {
    EXPECT_LE(run.outcome.results[i - 1].cost, run.outcome.results[i].cost);
  }
}

TEST(Search, GlobalStartPosesSlideAlongTheApproachToAFacePastTheFingertips) {
  // The side tea box case: the upright box's near face lies 1.5 cm past the fingertips of the intended grasp, so no
  // start pose of the paper's grid (across the approach) holds a point between its fingers: only the turned ones
  // reach the face, with a fingertip corner, and their descent ends with nothing viable.
  Scene scene;
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.0, Eigen::Vector3d(0.13, 0.075, 0.16)));
  const GripperModel model;
  const double fingertips_past_pivot = model.box(BoxId::kSpace).max.x() - kPivotG.x();
  const Eigen::Vector3d pivot(-0.065 - 0.015 - fingertips_past_pivot, 0.0, 0.06);
  SearchParams paper;
  paper.max_advance = 0.0;
  const SearchRun without = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal, paper);
  EXPECT_TRUE(without.outcome.results.empty());

  const SearchRun run = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal);
  EXPECT_GT(run.outcome.candidates_touching, without.outcome.candidates_touching);
  ASSERT_FALSE(run.outcome.results.empty());
  const GraspResult& best = run.outcome.results.front();
  EXPECT_TRUE(best.viable);
  EXPECT_GT(best.features.target_points, 20u);
  EXPECT_EQ(best.features.collision_points, 0u);
  // The grasp moved in along the approach, past the near face, and no farther than the slide plus the descent.
  const Eigen::Vector3d moved = best.pose * kPivotG - pivot;
  EXPECT_GT(moved.x(), 0.015) << moved.transpose();
  const SearchParams p;
  EXPECT_LT(moved.x(), p.max_advance + 2.0 * (p.coarse_steps + p.max_deep_steps) * p.translation_step);

  SearchParams bad;
  bad.max_advance = -0.01;
  EXPECT_FALSE(validate(bad).empty());
  bad.max_advance = 0.05;
  bad.advance_step = 0.0;
  EXPECT_FALSE(validate(bad).empty());
}

TEST(Search, PivotRegionKeepsTheGraspOnTheAimedObjectBehindAnObstacle) {
  // The paper's figure 7: the upright tea box, narrow side to the hand, and a soup can standing before it, off the
  // approach line. Unbounded, the global search takes the can (nearer the intended grasp); with the box's region
  // the grasp stays on the box, above the can.
  Scene scene;
  const Eigen::Vector3d box_size(0.13, 0.075, 0.16);
  scene.shapes.push_back(boxOnTable(0.0, 0.0, 0.0, box_size));
  const double can_x = -0.065 - 0.0225 - 0.0325, can_y = -0.05, can_d = 0.065, can_h = 0.10;
  scene.shapes.push_back(cylinderOnTable(can_x, can_y, can_d, can_h));
  const GripperModel model;
  const double fingertips_past_pivot = model.box(BoxId::kSpace).max.x() - kPivotG.x();
  // Fingertips 6 cm above the table and 2.5 cm short of the box's near face, the can's middle level with the
  // pivot: the simulated side pregrasp's grasp (pick_executive's side_standoff) in the obstacle scene.
  const Eigen::Vector3d pivot(-0.065 - 0.025 - fingertips_past_pivot, 0.0, 0.06);
  const auto onCan = [&](const Eigen::Vector3d& p) {
    return p.z() < can_h && std::hypot(p.x() - can_x, p.y() - can_y) < 0.5 * can_d + 0.02;
  };
  const SearchRun unbounded = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal);
  ASSERT_FALSE(unbounded.outcome.results.empty());
  const Eigen::Vector3d first = unbounded.outcome.results.front().pose * kPivotG;
  EXPECT_TRUE(onCan(first)) << "the unbounded search must take the can for this test to show anything: "
                            << first.transpose();

  SearchParams params;
  const double margin = 0.015;
  params.pivot_region = Eigen::AlignedBox3d(Eigen::Vector3d(-0.065 - margin, -0.0375 - margin, 0.0),
                                            Eigen::Vector3d(0.065 + margin, 0.0375 + margin, 0.16 + margin));
  EXPECT_TRUE(validate(params).empty());
  const SearchRun run = runSearch(scene, sideGrasp(pivot, 0.0), SearchMode::kGlobal, params);
  ASSERT_FALSE(run.outcome.results.empty());
  for (const GraspResult& r : run.outcome.results) {
    const Eigen::Vector3d p = r.pose * kPivotG;
    EXPECT_TRUE(params.pivot_region.contains(p)) << p.transpose();
    EXPECT_FALSE(onCan(p)) << p.transpose();
  }
  const GraspResult& best = run.outcome.results.front();
  EXPECT_EQ(best.features.collision_points, 0u);
  EXPECT_GT(best.features.target_points, 20u);
  // Above the can: the fingers clear its top.
  EXPECT_GT((best.pose * kPivotG).z(), can_h) << (best.pose * kPivotG).transpose();

  // The local search from the region's grasp stays in it too; a single pose outside it is not viable.
  const SearchRun local = runSearch(scene, best.pose, SearchMode::kLocal, params);
  ASSERT_FALSE(local.outcome.results.empty());
  EXPECT_TRUE(params.pivot_region.contains(local.outcome.results.front().pose * kPivotG));
  const SearchRun can = runSearch(scene, unbounded.outcome.results.front().pose, SearchMode::kSinglePose, params);
  ASSERT_EQ(can.outcome.results.size(), 1u);
  EXPECT_FALSE(can.outcome.results.front().viable);
  // A region holding the can grasp's pivot but not the can: the points between the fingers lie outside it, so the
  // pose is not viable, unless every point may (max_outside_region 1: the pivot alone is bounded).
  SearchParams around_pivot;
  const Eigen::Vector3d can_pivot = unbounded.outcome.results.front().pose * kPivotG;
  around_pivot.pivot_region =
      Eigen::AlignedBox3d(can_pivot - Eigen::Vector3d::Constant(0.005), can_pivot + Eigen::Vector3d::Constant(0.005));
  // Scored on the unbounded search's own cloud, where that pose was viable.
  GraspEvaluator at_can(model, unbounded.cloud, PoseFrame(unbounded.outcome.results.front().pose, kPivotG),
                        EvaluationParams());
  EXPECT_TRUE(search(at_can, SearchMode::kSinglePose, SearchParams()).results.front().viable);
  EXPECT_FALSE(search(at_can, SearchMode::kSinglePose, around_pivot).results.front().viable);
  // A search in that region says why it found nothing: descents that ended viable but for the region.
  GraspEvaluator local_at_can(model, unbounded.cloud, PoseFrame(unbounded.outcome.results.front().pose, kPivotG),
                              EvaluationParams());
  const SearchOutcome refused = search(local_at_can, SearchMode::kLocal, around_pivot);
  EXPECT_TRUE(refused.results.empty());
  EXPECT_GT(refused.outside_region, 0u);
  around_pivot.max_outside_region = 1.0;
  EXPECT_TRUE(search(at_can, SearchMode::kSinglePose, around_pivot).results.front().viable);
  const SearchOutcome allowed = search(local_at_can, SearchMode::kLocal, around_pivot);
  EXPECT_FALSE(allowed.results.empty());
  EXPECT_EQ(allowed.outside_region, 0u);
  around_pivot.max_outside_region = 1.5;
  EXPECT_FALSE(validate(around_pivot).empty());

  SearchParams bad;
  bad.pivot_region = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, std::nan(""), 0.1));
  EXPECT_FALSE(validate(bad).empty());
}

TEST(Search, RecentringMovesTheGridOntoTheNearestObject) {
  // A can 11 cm off the pregrasp, another 20 cm off the other way: the grid moves onto the nearer one only.
  Scene scene;
  scene.shapes.push_back(cylinderOnTable(0.11, 0.0, 0.066, 0.10));
  scene.shapes.push_back(cylinderOnTable(-0.20, 0.05, 0.066, 0.10));
  const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.09}, 0.0);
  const SearchRun run = runSearch(scene, intended, SearchMode::kGlobal);
  const PoseFrame frame(intended, kPivotG);
  Eigen::Isometry3d moved;
  ASSERT_TRUE(recentredIntended(*run.cloud, frame, SearchParams(), &moved));
  // Moved across the approach only (the grid plane of a top grasp is the table's), onto the near can: the camera at
  // the pregrasp, below the can's top, sees only the half of its side facing it, so the middle of what it sees lies
  // short of the axis (2r / pi = 2.1 cm for a hollow half-cylinder), but within the can's radius.
  EXPECT_TRUE(moved.linear().isApprox(intended.linear()));
  EXPECT_NEAR(moved.translation().z(), intended.translation().z(), 1e-9);
  const Eigen::Vector3d pivot = moved * kPivotG;
  EXPECT_LT((pivot.head<2>() - Eigen::Vector2d(0.11, 0.0)).norm(), 0.033) << pivot.transpose();
  // The second search from there grasps the near can.
  const SearchRun again = runSearch(scene, moved, SearchMode::kGlobal);
  ASSERT_FALSE(again.outcome.results.empty());
  const Eigen::Vector3d grasp = again.outcome.results.front().pose * kPivotG;
  EXPECT_LT((grasp.head<2>() - Eigen::Vector2d(0.11, 0.0)).norm(), 0.033) << grasp.transpose();

  // A speck nearer than the can (a 6 mm cube: a few points, like stereo mismatches at the fingers' edges) is passed
  // over; the grid still moves onto the can.
  Scene speckled = scene;
  speckled.shapes.push_back(boxOnTable(0.05, 0.0, 0.0, Eigen::Vector3d(0.006, 0.006, 0.006)));
  const SearchRun speck_run = runSearch(speckled, intended, SearchMode::kGlobal);
  ASSERT_TRUE(recentredIntended(*speck_run.cloud, frame, SearchParams(), &moved));
  EXPECT_LT(((moved * kPivotG).head<2>() - Eigen::Vector2d(0.11, 0.0)).norm(), 0.033);
  // Points well behind the pivot, towards the camera, are not objects (the hand's own speckle hangs there, about
  // 7 cm behind the pivot of a pregrasp's grasp): a 2 cm cube floating 7-9 cm above the pivot beside it is passed
  // over too.
  Scene floating = scene;
  floating.shapes.push_back(boxOnTable(0.04, 0.0, 0.0, Eigen::Vector3d(0.02, 0.02, 0.02), 0.16));
  const SearchRun floating_run = runSearch(floating, intended, SearchMode::kGlobal);
  ASSERT_TRUE(recentredIntended(*floating_run.cloud, frame, SearchParams(), &moved));
  EXPECT_LT(((moved * kPivotG).head<2>() - Eigen::Vector2d(0.11, 0.0)).norm(), 0.033);
  SearchParams no_depth_limit;
  no_depth_limit.recentre_depth = 1.0;  // without the rule, the cube would be the nearest object
  ASSERT_TRUE(recentredIntended(*floating_run.cloud, frame, no_depth_limit, &moved));
  EXPECT_LT(((moved * kPivotG).head<2>() - Eigen::Vector2d(0.04, 0.0)).norm(), 0.01);
  // Nothing to move to: an object within one grid cell of the pivot (the first grid covered it), or no points.
  Scene near;
  near.shapes.push_back(cylinderOnTable(0.02, 0.0, 0.066, 0.10));
  EXPECT_FALSE(recentredIntended(*runSearch(near, intended, SearchMode::kGlobal).cloud, frame, SearchParams(), &moved));
  Scene empty;
  EXPECT_FALSE(
      recentredIntended(*runSearch(empty, intended, SearchMode::kGlobal).cloud, frame, SearchParams(), &moved));
  // Nor an object farther than recentre_max_shift (default 20 cm; here 8 cm, short of the near can's 11 cm).
  SearchParams short_reach;
  short_reach.recentre_max_shift = 0.08;
  EXPECT_FALSE(recentredIntended(*run.cloud, frame, short_reach, &moved));
}

TEST(Search, CancelStopsTheSearch) {
  Scene scene;
  scene.shapes.push_back(cylinderOnTable(0.0, 0.0, 0.066, 0.10));
  const GripperModel model;
  const PoseFrame frame(topGrasp({0, 0, 0.09}, 0.0), kPivotG);
  const Eigen::Isometry3d camera =
      grasp_adjust::testing::lookAt(frame.intended().translation(), frame.intended() * Eigen::Vector3d(1, 0, 0));
  const auto sensor = grasp_adjust::testing::renderCloud(scene, camera, 160, 120, 80.0);
  auto cloud = prepareCloud(sensor, camera.cast<float>(), PrepareParams(), true, 0.0, Region());
  GraspEvaluator ev(model, cloud, frame, EvaluationParams());
  int calls = 0;
  const SearchOutcome out =
      search(ev, SearchMode::kGlobal, SearchParams(), [&](const SearchProgress&) { return ++calls < 3; });
  EXPECT_TRUE(out.cancelled);
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(out.results.empty());
}

TEST(Search, CropToSearchRegionChangesNothing) {
  const Scene scene = grasp_adjust::testing::clutteredTabletop();
  const GripperModel model;
  const PoseFrame frame(topGrasp({0.0, 0.0, 0.07}, 0.3), kPivotG);
  const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt({0, 0, 0.25}, {0, 0, 0});
  const auto sensor = grasp_adjust::testing::renderCloud(scene, camera, 320, 240, 160.0);
  PrepareParams pp;
  pp.voxel_size = 0;  // voxel grids depend on the cloud's bounds; compare raw points
  auto full = prepareCloud(sensor, camera.cast<float>(), pp, true, 0.0, Region());
  auto cropped = prepareCloud(sensor, camera.cast<float>(), pp, true, 0.0,
                              searchRegion(SearchMode::kLocal, frame, model, SearchParams()));
  GraspEvaluator a(model, full, frame, EvaluationParams()), b(model, cropped, frame, EvaluationParams());
  const SearchOutcome ra = search(a, SearchMode::kLocal, SearchParams());
  const SearchOutcome rb = search(b, SearchMode::kLocal, SearchParams());
  ASSERT_EQ(ra.results.size(), rb.results.size());
  for (size_t i = 0; i < ra.results.size(); ++i) {
    EXPECT_EQ(ra.results[i].features.value, rb.results[i].features.value);
    EXPECT_TRUE(ra.results[i].pose.isApprox(rb.results[i].pose));
  }
}

TEST(Prepare, ImageRectangleGivesTheWholeImagesPointsAndNormals) {
  // The benchmark's view (640 x 480, 0.25 m above the clutter: stride 3), default preparation (voxels, outliers).
  const Scene scene = grasp_adjust::testing::clutteredTabletop();
  const GripperModel model;
  const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt({0, 0, 0.25}, {0, 0, 0});
  const auto sensor = grasp_adjust::testing::renderCloud(scene, camera, 640, 480, 320.0, 1.5, 0.001);
  PrepareParams whole, rect;
  whole.crop_image = false;
  whole.outlier_min_neighbours = rect.outlier_min_neighbours = 3;
  size_t compared = 0;
  for (const auto& mode_pivot :
       {std::make_pair(SearchMode::kLocal, Eigen::Vector3d(0.0, 0.0, 0.07)),
        std::make_pair(SearchMode::kLocal, Eigen::Vector3d(0.09, -0.06, 0.05)),
        std::make_pair(SearchMode::kGlobal, Eigen::Vector3d(-0.05, 0.04, 0.06)),
        std::make_pair(SearchMode::kLocal, Eigen::Vector3d(0.0, 0.0, 0.9))}) {  // above everything: empty
    const PoseFrame frame(topGrasp(mode_pivot.second, 0.3), kPivotG);
    const Region region = searchRegion(mode_pivot.first, frame, model, SearchParams());
    const auto a = prepareCloud(sensor, camera.cast<float>(), whole, true, 0.0, region);
    const auto b = prepareCloud(sensor, camera.cast<float>(), rect, true, 0.0, region);
    const PrepareStats &sa = a->stats(), &sb = b->stats();
    EXPECT_EQ(sa.input_points, sb.input_points);
    EXPECT_EQ(sa.finite_points, sb.finite_points);
    EXPECT_EQ(sa.above_table, sb.above_table);
    EXPECT_EQ(sa.in_region, sb.in_region);
    EXPECT_EQ(sa.outliers, sb.outliers);
    ASSERT_EQ(a->size(), b->size()) << mode_pivot.second.transpose();
    for (size_t i = 0; i < a->size(); ++i) {
      ASSERT_EQ(a->points()[i], b->points()[i]) << i;
      for (int k = 0; k < 3; ++k) {
        const float na = a->normals()[i][k], nb = b->normals()[i][k];
        ASSERT_TRUE(na == nb || (std::isnan(na) && std::isnan(nb))) << i << ": " << na << " vs " << nb;
      }
    }
    compared += a->size();
  }
  EXPECT_GT(compared, 1000u) << "the regions hold points";
}

TEST(Prepare, SampleSpacingAndStrideFollowTheCamera) {
  // A table 0.25 m below a 640 x 480 camera with f = 320 px: neighbouring pixels lie 0.25 / 320 m apart.
  Scene scene;
  const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt({0, 0, 0.25}, {0, 0, 0});
  const auto near = grasp_adjust::testing::renderCloud(scene, camera, 640, 480, 320.0);
  EXPECT_NEAR(sampleSpacing(near), 0.25 / 320.0, 0.05e-3);
  // Stride 3 keeps the 3 mm voxels filled (0.78 mm * 3 < 3 mm): the normals cloud is one third per axis.
  EXPECT_EQ(computeNormals(near, PrepareParams())->width, (640u + 2) / 3);
  // Twice as far, the spacing doubles and the stride drops to 1 (1.56 mm * 2 > 3 mm).
  const auto far =
      grasp_adjust::testing::renderCloud(scene, grasp_adjust::testing::lookAt({0, 0, 0.5}, {0, 0, 0}), 640, 480, 320.0);
  EXPECT_EQ(computeNormals(far, PrepareParams())->width, 640u);
  PrepareParams off;
  off.max_normal_stride = 1;
  EXPECT_EQ(computeNormals(near, off)->width, 640u);
  EXPECT_EQ(sampleSpacing(pcl::PointCloud<pcl::PointXYZ>()), 0.f);
}

TEST(Prepare, NormalsOfASmallerImageAfterALargerOneOnTheSameThread) {
  // computeNormals keeps one PCL estimator per thread. PCL 1.13's integral images keep the old width and height when
  // a smaller image fits their buffers, and then read past the end of the smaller input: this crashed the pipeline's
  // manager (pcl::IntegralImage2D::computeIntegralImages, a read just past a mapping). A large image, then smaller
  // ones (the crops of the pipeline shrink and grow), must give the normals a fresh thread computes. 8 x 6 is smaller
  // than the smoothing window: PCL's integral images crash on it, so it takes the unorganised path.
  Scene scene;
  const Eigen::Isometry3d camera = grasp_adjust::testing::lookAt({0, 0, 0.5}, {0, 0, 0});
  PrepareParams params;
  params.max_normal_stride = 1;
  const auto large = grasp_adjust::testing::renderCloud(scene, camera, 640, 480, 320.0);
  ASSERT_EQ(computeNormals(large, params)->width, 640u);
  for (const auto& size : {std::make_pair(320, 240), std::make_pair(8, 6), std::make_pair(200, 300)}) {
    const auto small = grasp_adjust::testing::renderCloud(scene, camera, size.first, size.second, 160.0);
    const auto here = computeNormals(small, params);
    pcl::PointCloud<pcl::PointNormal>::Ptr fresh;
    std::thread([&] { fresh = computeNormals(small, params); }).join();
    ASSERT_EQ(here->size(), fresh->size());
    size_t finite = 0;
    for (size_t i = 0; i < here->size(); ++i) {
      const float a = (*here)[i].normal_z, b = (*fresh)[i].normal_z;
      ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << size.first << " x " << size.second << ", " << i;
      finite += std::isfinite(a) ? 1 : 0;
    }
    EXPECT_GT(finite, here->size() / 4) << size.first << " x " << size.second;
  }
}

TEST(CellGrid, BuildIsAStableCountingSortOfItsCells) {
  // Several sizes, clustered runs of one cell (as in a cloud sorted by another grid) and scattered points.
  for (size_t n : {size_t{0}, size_t{1}, size_t{2}, size_t{7}, size_t{1000}, size_t{1001}}) {
    std::vector<float> x(n), y(n), z(n);
    for (size_t i = 0; i < n; ++i) {
      const bool run = (i / 16) % 2 == 0;  // 16 points in one cell, then 16 scattered ones
      x[i] = run ? 0.005f + 0.05f * (i / 32 % 4) : 0.0013f * (i * 37 % 101);
      y[i] = run ? 0.005f : 0.0011f * (i * 53 % 97);
      z[i] = run ? 0.015f : 0.0009f * (i * 71 % 89);
    }
    CellGrid grid;
    std::vector<uint32_t> order;
    grid.build(n, x.data(), y.data(), z.data(), 0.01f, 1u << 20, order);
    ASSERT_EQ(order.size(), n);
    if (n == 0) {
      EXPECT_TRUE(grid.empty());
      continue;
    }
    std::vector<bool> seen(n, false);
    for (uint32_t i : order) {
      ASSERT_LT(i, n);
      EXPECT_FALSE(seen[i]) << "index " << i << " twice";
      seen[i] = true;
    }
    // Every slot of cell (i, j, k) holds a point of that cell, in ascending input order (stable).
    size_t slots = 0;
    for (int k = 0; k < grid.dims[2]; ++k) {
      for (int j = 0; j < grid.dims[1]; ++j) {
        for (int i = 0; i < grid.dims[0]; ++i) {
          const uint32_t begin = grid.offset(i, j, k), end = grid.endOffset(i, j, k);
          ASSERT_LE(begin, end);
          for (uint32_t s = begin; s < end; ++s) {
            const uint32_t p = order[s];
            EXPECT_EQ(grid.cellOf(x[p], 0), i);
            EXPECT_EQ(grid.cellOf(y[p], 1), j);
            EXPECT_EQ(grid.cellOf(z[p], 2), k);
            if (s > begin) {
              EXPECT_LT(order[s - 1], p) << "cell (" << i << ", " << j << ", " << k << ") not stable";
            }
          }
          slots += end - begin;
        }
      }
    }
    EXPECT_EQ(slots, n);
  }
}

TEST(PoseMemo, KeepsEveryResultThroughGrowthAndMeetsRoundedKeys) {
  PoseMemo memo;
  auto offset = [](int i) {
    PoseOffset s;
    s.translation = Eigen::Vector3d(0.002 * (i % 20), 0.002 * (i / 20 % 20), 0.002 * (i / 400));
    s.yaw = 0.05 * (i % 7);
    return s;
  };
  // More results than the first table holds (4096 slots, at most half full): the memo grows several times.
  const int n = 10000;
  const GraspResult* first = nullptr;
  for (int i = 0; i < n; ++i) {
    GraspResult r;
    r.cost = i;
    const GraspResult& stored = memo.put(offset(i), r);
    if (i == 0) first = &stored;
  }
  EXPECT_EQ(first->cost, 0.0) << "a stored result moved when the memo grew";
  for (int i = 0; i < n; ++i) {
    // The same pose reached along another path: float rounding far below 1 nm.
    PoseOffset s = offset(i);
    s.translation.x() += 1e-12;
    const GraspResult* r = memo.find(s);
    ASSERT_NE(r, nullptr) << i;
    EXPECT_EQ(r->cost, i);
  }
  EXPECT_EQ(memo.hits(), static_cast<size_t>(n));
  PoseOffset absent = offset(3);
  absent.translation.z() += 0.001;
  EXPECT_EQ(memo.find(absent), nullptr);
  // put() on a stored pose replaces its result.
  GraspResult again;
  again.cost = -1;
  memo.put(offset(5), again);
  EXPECT_EQ(memo.find(offset(5), false)->cost, -1.0);
  EXPECT_EQ(memo.hits(), static_cast<size_t>(n));
}

namespace {
/// A roll of tape lying on the table at (x, y): 16 boxes around a 7.6 cm hole, 12 cm across and 5 cm high, turned
/// @p yaw (as pr2_sim_bullet's hollow cylinders).
Scene tapeRoll(double x, double y, double yaw) {
  Scene scene;
  const double outer = 0.06, inner = 0.038;
  for (int k = 0; k < 16; ++k) {
    const double a = yaw + 2.0 * M_PI * k / 16;
    const double r = 0.5 * (outer + inner);
    scene.shapes.push_back(boxOnTable(x + r * std::cos(a), y + r * std::sin(a), a,
                                      Eigen::Vector3d(outer - inner, 2.0 * outer * std::tan(M_PI / 16), 0.05)));
  }
  return scene;
}
}  // namespace

TEST(Search, ViableFallbackKeepsTheBestViablePoseWhenNoDescentEndsViable) {
  // A roll of tape grasped by its wall, one finger in the hole: a narrow basin, out of which the descents of some
  // placements all end a few points inside the wall (collision is a soft cost term). The poses scored on the way
  // held viable grasps of the wall.
  int rescued = 0;
  for (int i = 0; i < 12; ++i) {
    const double yaw = 0.07 * i, dx = 0.004 * (i % 5) - 0.008, dy = 0.003 * (i % 3);
    const Scene scene = tapeRoll(dx, dy, yaw);
    const Eigen::Isometry3d intended = topGrasp({0.0, 0.0, 0.03}, 0.3 * i);
    SearchParams paper;
    paper.viable_fallback = false;
    const SearchRun without = runSearch(scene, intended, SearchMode::kGlobal, paper);
    const SearchRun with = runSearch(scene, intended, SearchMode::kGlobal);
    ASSERT_FALSE(with.outcome.results.empty()) << "placement " << i;
    const GraspResult& best = with.outcome.results.front();
    EXPECT_TRUE(best.viable);
    EXPECT_EQ(best.features.collision_points, 0u) << "placement " << i;
    EXPECT_GE(best.features.space_points, 15u);
    const Eigen::Vector3d pivot = best.pose * kPivotG;
    const double r = (pivot.head<2>() - Eigen::Vector2d(dx, dy)).norm();
    EXPECT_GT(r, 0.036) << "placement " << i << ": the grasp point lies on the wall";
    EXPECT_LT(r, 0.062) << "placement " << i;
    EXPECT_EQ(with.outcome.fallback, without.outcome.results.empty()) << "placement " << i;
    if (!without.outcome.results.empty()) {
      // A descent ended viable: the search is the paper's.
      ASSERT_EQ(with.outcome.results.size(), without.outcome.results.size());
      EXPECT_TRUE(best.pose.isApprox(without.outcome.results.front().pose));
    } else {
      ++rescued;
      EXPECT_EQ(with.outcome.results.size(), 1u);
    }
  }
  EXPECT_GE(rescued, 1) << "no placement needed the fallback: the test no longer covers it";
}
