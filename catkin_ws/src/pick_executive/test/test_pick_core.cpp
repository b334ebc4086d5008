// Core of the pick executive: the paper's fixed pregrasps, the back-off, pose checks, pad contacts and the verdict.
#include "pick_executive/pick_core.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pick_executive {
namespace {

Eigen::Vector3d tipsOf(const Workspace& ws, const Eigen::Isometry3d& g) {
  return g * Eigen::Vector3d(ws.fingertip_offset, 0, 0);
}

TEST(Pregrasp, TopHasFingertips18cmAboveTheTablePointingDown) {
  Workspace ws;
  const Eigen::Isometry3d g = topPregrasp(ws);
  EXPECT_NEAR(tipsOf(ws, g).z(), 0.75 + 0.18, 1e-12);
  EXPECT_NEAR(tipsOf(ws, g).x(), 0.6, 1e-12);
  EXPECT_NEAR(tipsOf(ws, g).y(), 0.0, 1e-12);
  EXPECT_TRUE(g.linear().col(0).isApprox(Eigen::Vector3d(0, 0, -1)));
  // Fingers close across the robot-to-centre direction (world y here), as pr2_sim_bullet's top poses do.
  EXPECT_TRUE(g.linear().col(1).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(g.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(isTopGrasp(g));
  // The simulator's grasp_demo pose: G at table + 0.18 + 0.186, rotated +90 deg about y.
  const Eigen::Quaterniond demo(std::cos(M_PI / 4), 0, std::sin(M_PI / 4), 0);
  EXPECT_NEAR(Eigen::Quaterniond(g.linear()).angularDistance(demo), 0.0, 1e-9);
  EXPECT_NEAR(g.translation().z(), 0.75 + 0.18 + 0.186, 1e-12);
}

TEST(Pregrasp, SidePointsAtTheCentreWithFingertips6cmAboveTheTable) {
  Workspace ws;
  ws.centre = Eigen::Vector2d(0.6, 0.3);
  ws.robot = Eigen::Vector2d(0.0, 0.0);
  const Eigen::Isometry3d g = sidePregrasp(ws);
  const Eigen::Vector3d tips = tipsOf(ws, g);
  EXPECT_NEAR(tips.z(), 0.75 + 0.06, 1e-12);
  const Eigen::Vector3d gx = g.linear().col(0);
  EXPECT_NEAR(gx.z(), 0.0, 1e-12);
  EXPECT_TRUE(g.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  // Gx points from the fingertips at the centre, which is side_standoff ahead.
  const Eigen::Vector3d to_centre = Eigen::Vector3d(0.6, 0.3, tips.z()) - tips;
  EXPECT_NEAR(to_centre.norm(), ws.side_standoff, 1e-12);
  EXPECT_TRUE(to_centre.normalized().isApprox(gx));
  EXPECT_FALSE(isTopGrasp(g));
}

TEST(Pregrasp, BackOffMovesAgainstGxOnly) {
  Workspace ws;
  const Eigen::Isometry3d grasp = topPregrasp(ws);
  const Eigen::Isometry3d pre = backOff(grasp, 0.1);
  EXPECT_TRUE((pre.translation() - grasp.translation()).isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_TRUE(pre.linear().isApprox(grasp.linear()));
  EXPECT_TRUE(backOff(pre, -0.1).isApprox(grasp));
}

TEST(Pregrasp, WorkspaceValidation) {
  Workspace ws;
  EXPECT_EQ(ws.validate(), "");
  ws.robot = ws.centre;
  EXPECT_NE(ws.validate(), "");
  ws = Workspace();
  ws.table_height = std::nan("");
  EXPECT_NE(ws.validate(), "");
  ws = Workspace();
  ws.top_clearance = 0;
  EXPECT_NE(ws.validate(), "");
}

TEST(Views, ArcAboutTheTargetEndsAtThePregrasp) {
  const Workspace ws;
  const Eigen::Isometry3d top = topPregrasp(ws);
  const Eigen::Vector3d target = backOff(top, -0.2).translation();
  const auto views = viewArc(top, target, ws.robot, 3, 0.6);
  ASSERT_EQ(views.size(), 3u);
  EXPECT_TRUE(views.back().isApprox(top, 1e-9)) << "the pregrasp's own view comes last";
  for (const auto& v : views) {
    EXPECT_NEAR((v.translation() - target).norm(), 0.2, 1e-9) << "every view as far from the target";
    EXPECT_NEAR((v.linear().col(0)).dot((target - v.translation()).normalized()), 1.0, 1e-9) << "Gx at the target";
  }
  // Top pregrasp over (0.6, 0) seen from the robot at the origin: the views swing towards and away from the robot
  // (x), not sideways, by +-0.3 rad.
  EXPECT_NEAR(views[0].translation().y(), top.translation().y(), 1e-9);
  EXPECT_NEAR(std::abs(views[0].translation().x() - views[1].translation().x()), 2 * 0.2 * std::sin(0.3), 1e-9);
  EXPECT_NEAR(std::acos(views[0].linear().col(0).dot(top.linear().col(0))), 0.3, 1e-9);
  // Side pregrasp: the views swing about the vertical, at the pregrasp's height.
  const Eigen::Isometry3d side = sidePregrasp(ws);
  const auto side_views = viewArc(side, backOff(side, -0.2).translation(), ws.robot, 2, 0.4);
  ASSERT_EQ(side_views.size(), 2u);
  for (const auto& v : side_views) EXPECT_NEAR(v.translation().z(), side.translation().z(), 1e-9);
  EXPECT_GT(std::abs(side_views[0].translation().y() - side_views[1].translation().y()), 0.05);
  EXPECT_EQ(viewArc(top, target, ws.robot, 1, 0.6).size(), 1u);
  EXPECT_TRUE(viewArc(top, target, ws.robot, 4, 0.0).front().isApprox(top));
}

TEST(Pose, CloseToWithinBothTolerances) {
  const Eigen::Isometry3d a = topPregrasp(Workspace());
  Eigen::Isometry3d b = a;
  b.translation().z() -= 0.02;
  EXPECT_TRUE(closeTo(a, b, 0.03, 0.1));
  EXPECT_FALSE(closeTo(a, b, 0.01, 0.1));
  b.rotate(Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitY()));
  EXPECT_FALSE(closeTo(a, b, 0.03, 0.1));
  EXPECT_TRUE(closeTo(a, b, 0.03, 0.2));
}

TEST(Pose, Validation) {
  EXPECT_EQ(validatePose(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond::Identity()), "");
  EXPECT_NE(validatePose(Eigen::Vector3d(1, std::nan(""), 3), Eigen::Quaterniond::Identity()), "");
  EXPECT_NE(validatePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1.1, 0, 0, 0)), "");
  EXPECT_EQ(validatePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1.0005, 0, 0, 0)), "");
  EXPECT_NE(validatePose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)), "");
}

TEST(Pads, OnlyPadCellsAboveTheMarginCount) {
  const std::vector<int16_t> base(22, 2000);
  std::vector<int16_t> now = base;
  EXPECT_FALSE(padTouched(base, now, 225));
  now[3] = 9000;  // tip cell: a table or a neighbour, not a held object
  EXPECT_FALSE(padTouched(base, now, 225));
  now[15] = 2225;  // at the margin, not above
  EXPECT_FALSE(padTouched(base, now, 225));
  now[15] = 2226;
  EXPECT_TRUE(padTouched(base, now, 225));
  EXPECT_FALSE(padTouched(std::vector<int16_t>(5, 0), now, 225));  // wrong length: no pad cells to compare
}

TEST(Pads, BaselineIsThePerCellMaximum) {
  const std::vector<std::vector<int16_t>> samples{{1, 5, 3}, {4, 2, 3}, {9, 9}};
  EXPECT_EQ(baselineOf(samples), (std::vector<int16_t>{4, 5, 3}));
  EXPECT_TRUE(baselineOf({}).empty());
}

TEST(Verdict, NeedsAnOpeningAndBothPads) {
  HoldParams p;
  HoldEvidence e;
  e.gap = 0.064;
  e.pads_known = e.left_pad = e.right_pad = true;
  EXPECT_TRUE(judgeHold(e, p).held);
  e.right_pad = false;
  EXPECT_FALSE(judgeHold(e, p).held);
  EXPECT_NE(judgeHold(e, p).reason.find("right"), std::string::npos);
  e.right_pad = true;
  e.gap = 0.0015;  // fingers closed on nothing
  EXPECT_FALSE(judgeHold(e, p).held);
  e.gap = 0.064;
  e.pads_known = false;
  EXPECT_FALSE(judgeHold(e, p).held);
  p.require_pads = false;
  EXPECT_TRUE(judgeHold(e, p).held);
}

TEST(Bin, ReleasePointsCoverTheGridBeforeRepeating) {
  const Eigen::Vector2d centre(0.6, -0.65);
  std::vector<Eigen::Vector2d> seen;
  for (int n = 0; n < 9; ++n) {
    const Eigen::Vector2d p = binReleasePoint(centre, 0.09, n);
    EXPECT_LE((p - centre).cwiseAbs().maxCoeff(), 0.09 + 1e-12) << "release " << n;
    for (const Eigen::Vector2d& q : seen) EXPECT_GT((p - q).norm(), 0.089) << "release " << n << " repeats a point";
    seen.push_back(p);
  }
  // The first two are opposite corners; the ninth is the centre; the tenth starts again.
  EXPECT_NEAR((seen[0] - seen[1]).norm(), 2 * 0.09 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR((seen[8] - centre).norm(), 0.0, 1e-12);
  EXPECT_NEAR((binReleasePoint(centre, 0.09, 9) - seen[0]).norm(), 0.0, 1e-12);
  EXPECT_NEAR((binReleasePoint(centre, 0.0, 4) - centre).norm(), 0.0, 1e-12);  // spread 0: always the centre
}

TEST(Phases, NamesMatchTheAction) {
  EXPECT_STREQ(phaseName(Phase::kMoveToPregrasp), "MOVE_TO_PREGRASP");
  EXPECT_STREQ(phaseName(Phase::kMoveToNewPregrasp), "MOVE_TO_NEW_PREGRASP");
  EXPECT_STREQ(phaseName(Phase::kVerdict), "VERDICT");
}

}  // namespace
}  // namespace pick_executive
