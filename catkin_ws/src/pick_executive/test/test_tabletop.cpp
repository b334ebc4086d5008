#include "pick_executive/tabletop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pick_executive;

namespace {

/// Table points (2 mm noise-free grid) plus a box of the given size centred at (x, y), standing on the table.
void addBox(pcl::PointCloud<pcl::PointXYZ>& cloud, double x, double y, double sx, double sy, double sz, double yaw,
            double table = 0.75) {
  const double step = 0.004;
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto put = [&](double u, double v, double z) {
    cloud.push_back(pcl::PointXYZ(x + c * u - s * v, y + s * u + c * v, z));
  };
  for (double u = -sx / 2; u <= sx / 2; u += step)
    for (double v = -sy / 2; v <= sy / 2; v += step) put(u, v, table + sz);  // top
  for (double z = table; z <= table + sz; z += step) {
    for (double u = -sx / 2; u <= sx / 2; u += step) put(u, -sy / 2, z), put(u, sy / 2, z);
    for (double v = -sy / 2; v <= sy / 2; v += step) put(-sx / 2, v, z), put(sx / 2, v, z);
  }
}

pcl::PointCloud<pcl::PointXYZ> table(double table_z = 0.75) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (double x = 0.3; x <= 0.9; x += 0.005)
    for (double y = -0.3; y <= 0.3; y += 0.005) cloud.push_back(pcl::PointXYZ(x, y, table_z));
  return cloud;
}

}  // namespace

TEST(Tabletop, TwoBoxesTwoClustersNearestFirst) {
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.75, 0.2, 0.06, 0.04, 0.10, 0.0);  // far from the centre
  addBox(cloud, 0.62, -0.05, 0.08, 0.03, 0.05, 0.0);
  cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].centroid.x(), 0.62, 0.01);
  EXPECT_NEAR(clusters[0].centroid.y(), -0.05, 0.01);
  EXPECT_NEAR(clusters[0].max.z(), 0.80, 0.005);
  EXPECT_NEAR(clusters[1].centroid.x(), 0.75, 0.01);
  EXPECT_NEAR(clusters[1].max.z(), 0.85, 0.005);
  // The 8 x 3 cm box is narrow along y.
  EXPECT_GT(std::abs(clusters[0].minor_axis.y()), 0.99);
  EXPECT_NEAR(clusters[0].width, 0.03, 0.006);
}

TEST(Tabletop, ANearSquareBoxIsOutlinedAlongItsFacesAlsoBesideALowerObject) {
  // A lying spam can (10 x 8.5 cm, 6 cm high) turned 56 deg, as the head sees it: the top and, densely, the two
  // faces towards the head (its points seen edge-on, along two sides of the outline).
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  const double yaw = 0.98, c = std::cos(yaw), s = std::sin(yaw), step = 0.004;
  auto put = [&](double u, double v, double z) {
    cloud.push_back(pcl::PointXYZ(0.55 + c * u - s * v, 0.02 + s * u + c * v, z));
  };
  for (double u = -0.05; u <= 0.05; u += step)
    for (double v = -0.0425; v <= 0.0425; v += step) put(u, v, 0.81);
  for (double z = 0.75; z <= 0.81; z += step / 4) {
    for (double u = -0.05; u <= 0.05; u += step) put(u, -0.0425, z);
    for (double v = -0.0425; v <= 0.0425; v += step) put(-0.05, v, z);
  }
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 1u);
  const TabletopCluster& box = clusters[0];
  // The fingers close along the 8.5 cm faces' normal (v), within 3 deg.
  EXPECT_GT(std::abs(box.minor_axis.dot(Eigen::Vector2d(-s, c))), std::cos(3 * M_PI / 180));
  EXPECT_NEAR(box.width, 0.085, 0.006);
  EXPECT_NEAR(box.length, 0.10, 0.006);
  EXPECT_GT(box.fill, 0.9);
  // A 4 cm foam ball against its seen end merges with it, and the outline (of the top band) is still the can's.
  for (double a = 0; a < M_PI / 2; a += 0.05)
    for (double b = 0; b < 2 * M_PI; b += 0.05)
      put(-0.05 - 0.022 + 0.02 * std::cos(a) * std::cos(b), 0.02 * std::cos(a) * std::sin(b),
          0.77 + 0.02 * std::sin(a));
  const auto merged = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_GT(merged[0].points, box.points + 40);  // the ball is in the cluster
  EXPECT_GT(std::abs(merged[0].minor_axis.dot(Eigen::Vector2d(-s, c))), std::cos(3 * M_PI / 180));
  EXPECT_NEAR(merged[0].width, 0.085, 0.006);
  EXPECT_NEAR(merged[0].length, 0.10, 0.006);
  // A standing cylinder fills about pi/4 of its square.
  pcl::PointCloud<pcl::PointXYZ> can = table();
  for (double r = 0; r <= 0.0325; r += step)
    for (double a = 0; a < 2 * M_PI; a += step / std::max(r, step))
      can.push_back(pcl::PointXYZ(0.55 + r * std::cos(a), 0.02 + r * std::sin(a), 0.85));
  const auto cylinders = segmentTabletop(can, ws, TabletopParams());
  ASSERT_EQ(cylinders.size(), 1u);
  EXPECT_NEAR(cylinders[0].width, 0.065, 0.006);
  EXPECT_NEAR(cylinders[0].fill, M_PI / 4, 0.05);
}

TEST(Tabletop, SliversComeAfterTheWellSeenObjects) {
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.60, 0.0, 0.012, 0.012, 0.025, 0.0);  // a 1.2 cm sliver at the centre: a few dozen voxels
  addBox(cloud, 0.72, 0.15, 0.06, 0.04, 0.10, 0.0);    // a whole object farther away
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_LT(clusters[1].points, 60u) << "a sliver";
  EXPECT_GE(clusters[1].points, 20u) << "a cluster still";
  EXPECT_GE(clusters[0].points, 60u);
  EXPECT_NEAR(clusters[0].centroid.x(), 0.72, 0.01) << "the well-seen object first";
  EXPECT_NEAR(clusters[1].centroid.x(), 0.60, 0.01);
  // Nearest first only: the sliver leads.
  TabletopParams nearest;
  nearest.well_seen_points = 0;
  const auto by_distance = segmentTabletop(cloud, ws, nearest);
  ASSERT_EQ(by_distance.size(), 2u);
  EXPECT_NEAR(by_distance[0].centroid.x(), 0.60, 0.01);
  nearest.well_seen_points = -1;
  EXPECT_FALSE(nearest.validate().empty());
}

TEST(Tabletop, AimedClusterIsTheOneSpanningTheAimNotTheNearerCentroid) {
  // The paper's figure 7 as the head sees it: the upright tea box (13 x 7.5 cm) whose middle lies 4 cm past the
  // workspace centre, and the soup can standing before it, off the side pregrasp's line.
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.64, 0.0, 0.13, 0.075, 0.16, 0.0);
  addBox(cloud, 0.52, -0.05, 0.065, 0.065, 0.10, 0.0);
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 2u);
  const Eigen::Vector2d centre = ws.centre;
  const int box = aimedCluster(clusters, centre, 0.2);
  ASSERT_GE(box, 0);
  EXPECT_NEAR(clusters[box].centroid.x(), 0.64, 0.01);
  // Aimed at a point between them but nearer the can's bounds: the can.
  const int can = aimedCluster(clusters, Eigen::Vector2d(0.56, -0.05), 0.2);
  ASSERT_GE(can, 0);
  EXPECT_NEAR(clusters[can].centroid.x(), 0.52, 0.01);
  // Inside both bounds (they overlap in no real scene, but ties are decided): the nearer centroid.
  std::vector<TabletopCluster> two(2);
  two[0].min = Eigen::Vector3d(0.0, 0.0, 0.0), two[0].max = Eigen::Vector3d(0.2, 0.2, 0.1);
  two[0].centroid = Eigen::Vector3d(0.1, 0.1, 0.05);
  two[1].min = Eigen::Vector3d(0.05, 0.05, 0.0), two[1].max = Eigen::Vector3d(0.08, 0.08, 0.1);
  two[1].centroid = Eigen::Vector3d(0.065, 0.065, 0.05);
  EXPECT_EQ(aimedCluster(two, Eigen::Vector2d(0.06, 0.06), 0.2), 1);
  // Nothing within reach, or nothing at all.
  EXPECT_EQ(aimedCluster(clusters, Eigen::Vector2d(1.2, 0.0), 0.2), -1);
  EXPECT_EQ(aimedCluster({}, centre, 0.2), -1);
}

TEST(Tabletop, EmptyTableAndOutOfRegionGiveNothing) {
  Workspace ws;
  EXPECT_TRUE(segmentTabletop(table(), ws, TabletopParams()).empty());
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.6, 0.6, 0.05, 0.05, 0.1, 0.0);  // beyond the 35 cm half size
  EXPECT_TRUE(segmentTabletop(cloud, ws, TabletopParams()).empty());
  EXPECT_TRUE(segmentTabletop(pcl::PointCloud<pcl::PointXYZ>(), ws, TabletopParams()).empty());
}

TEST(Tabletop, PregraspAboveLowObjectReachesItsHeight) {
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.55, 0.1, 0.10, 0.04, 0.03, M_PI / 4);  // a 3 cm high box turned 45 deg
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 1u);
  const double backoff = 0.10;
  const Eigen::Isometry3d pre = pregraspAbove(clusters[0], ws, backoff, 0.03, 0.015);
  // Gx straight down, Gy along the box's narrow side (45 deg), orthonormal.
  EXPECT_NEAR(pre.linear().col(0).z(), -1.0, 1e-9);
  EXPECT_NEAR(std::abs(pre.linear().col(1).dot(Eigen::Vector3d(-std::sqrt(0.5), std::sqrt(0.5), 0))), 1.0, 0.02);
  EXPECT_NEAR(pre.linear().determinant(), 1.0, 1e-9);
  // The grasp it stands for: fingertips 1.5 cm above the table (the 3 cm box's top minus 3 cm, clamped).
  const Eigen::Isometry3d grasp = backOff(pre, -backoff);
  const Eigen::Vector3d tips = grasp * Eigen::Vector3d(ws.fingertip_offset, 0, 0);
  EXPECT_NEAR(tips.z(), 0.765, 1e-6);
  EXPECT_NEAR(tips.x(), 0.55, 0.01);
  EXPECT_NEAR(tips.y(), 0.10, 0.01);
  // The fixed pregrasp's grasp would leave its fingertips 8 cm above the table, 5 cm above this box.
  const Eigen::Vector3d fixed_tips = backOff(topPregrasp(ws), -backoff) * Eigen::Vector3d(ws.fingertip_offset, 0, 0);
  EXPECT_NEAR(fixed_tips.z(), 0.83, 1e-6);
}

/// The PR2 hand's palm and fingers (grasp_adjust's default box model).
std::vector<grasp_adjust::Box> handBoxes() {
  const grasp_adjust::GripperModel model;
  return {model.box(grasp_adjust::BoxId::kPalm), model.box(grasp_adjust::BoxId::kLeftFinger),
          model.box(grasp_adjust::BoxId::kRightFinger)};
}

TEST(Tabletop, PointsInDescentCountsWhatLiesInOrAboveTheHand) {
  Workspace ws;
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.55, 0.0, 0.06, 0.04, 0.10, 0.0);  // the target: 4 cm wide along y (its minor axis)
  const auto clusters = segmentTabletop(cloud, ws, TabletopParams());
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].width, 0.04, 0.005);
  EXPECT_NEAR(clusters[0].length, 0.06, 0.005);
  const Eigen::Isometry3d pre = pregraspAbove(clusters[0], ws, 0.10, 0.03);
  // The target itself lies below the hand at its pregrasp (fingertips 7 cm above its top), the table too.
  EXPECT_EQ(pointsInDescent(cloud, pre, handBoxes(), 0.01), 0u);
  pcl::PointCloud<pcl::PointXYZ> probes;
  probes.push_back(pcl::PointXYZ(0.55, 0.06, 0.95));     // beside the target under the left finger's column
  probes.push_back(pcl::PointXYZ(0.55, -0.07, 1.40));    // far above the right finger: the hand comes down there
  probes.push_back(pcl::PointXYZ(0.55, 0.12, 0.95));     // beyond the fingers' outline and the margin
  probes.push_back(pcl::PointXYZ(0.55, 0.06, 0.78));     // under the fingertips at the pregrasp
  probes.push_back(pcl::PointXYZ(std::nanf(""), 0, 0));  // skipped
  EXPECT_EQ(pointsInDescent(probes, pre, handBoxes(), 0.01), 2u);
}

TEST(Tabletop, ClearPregraspTurnsAwayFromATallNeighbour) {
  Workspace ws;
  const auto hand = handBoxes();
  pcl::PointCloud<pcl::PointXYZ> cloud = table();
  addBox(cloud, 0.55, 0.0, 0.06, 0.04, 0.10, 0.0);  // target, fingers close along y
  const TabletopCluster target = segmentTabletop(cloud, ws, TabletopParams()).at(0);
  // Alone: the plain AUTO pregrasp.
  ClearPregrasp c = clearPregraspAbove(target, cloud, ws, 0.10, 0.03, hand, 0.01, 0.09, 0);
  EXPECT_EQ(c.turn, 0.0);
  EXPECT_EQ(c.blocking, 0u);
  EXPECT_TRUE(c.pose.isApprox(pregraspAbove(target, ws, 0.10, 0.03)));
  // A 25 cm bottle 8 cm beside it along the fingers' direction stands under the right finger's column: turned 90 deg,
  // the palm lies along the target's 6 cm side and the bottle is clear.
  pcl::PointCloud<pcl::PointXYZ> with_bottle = cloud;
  addBox(with_bottle, 0.55, -0.08, 0.05, 0.05, 0.25, 0.0);
  c = clearPregraspAbove(target, with_bottle, ws, 0.10, 0.03, hand, 0.01, 0.09, 0);
  EXPECT_GT(c.blocking_first, 20u);
  EXPECT_NEAR(c.turn, M_PI / 2, 1e-12);
  EXPECT_EQ(c.blocking, 0u);
  EXPECT_NEAR(c.pose.linear().col(0).z(), -1.0, 1e-9);  // still straight down, over the same point
  EXPECT_TRUE(c.pose.translation().isApprox(pregraspAbove(target, ws, 0.10, 0.03).translation()));
  EXPECT_NEAR(std::abs(c.pose.linear().col(1).x()), 1.0, 1e-6);  // fingers now close along x, across the 6 cm
  // A target 10 cm long cannot be grasped across its length (9 cm opening) nor turned 45 deg (10 cm across then):
  // it keeps the plain pregrasp, blocked or not.
  pcl::PointCloud<pcl::PointXYZ> long_cloud = table();
  addBox(long_cloud, 0.55, 0.0, 0.10, 0.04, 0.10, 0.0);
  const TabletopCluster long_target = segmentTabletop(long_cloud, ws, TabletopParams()).at(0);
  addBox(long_cloud, 0.55, -0.08, 0.05, 0.05, 0.25, 0.0);
  c = clearPregraspAbove(long_target, long_cloud, ws, 0.10, 0.03, hand, 0.01, 0.09, 0);
  EXPECT_EQ(c.turn, 0.0);
  EXPECT_GT(c.blocking, 0u);
  EXPECT_EQ(c.blocking, c.blocking_first);
  // A 3 cm square target can turn 45 deg too; boxed in on all four sides, it gets the turn (of the four) with the
  // fewest points in the way.
  pcl::PointCloud<pcl::PointXYZ> boxed_in = table();
  addBox(boxed_in, 0.55, 0.0, 0.03, 0.03, 0.10, 0.0);
  const TabletopCluster small = segmentTabletop(boxed_in, ws, TabletopParams()).at(0);
  addBox(boxed_in, 0.55, -0.08, 0.05, 0.05, 0.25, 0.0);
  addBox(boxed_in, 0.55, 0.08, 0.05, 0.05, 0.25, 0.0);
  addBox(boxed_in, 0.63, 0.0, 0.05, 0.05, 0.25, 0.0);
  addBox(boxed_in, 0.47, 0.0, 0.05, 0.05, 0.25, 0.0);
  c = clearPregraspAbove(small, boxed_in, ws, 0.10, 0.03, hand, 0.01, 0.09, 0);
  size_t fewest = std::numeric_limits<size_t>::max();
  for (const double turn : {0.0, M_PI / 2, M_PI / 4, -M_PI / 4}) {
    Eigen::Isometry3d pose = pregraspAbove(small, ws, 0.10, 0.03);
    pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
    fewest = std::min(fewest, pointsInDescent(boxed_in, pose, hand, 0.01));
  }
  EXPECT_GT(c.blocking_first, 0u);
  EXPECT_EQ(c.blocking, fewest);
}

TEST(Tabletop, ParamsValidate) {
  EXPECT_TRUE(TabletopParams().validate().empty());
  TabletopParams p;
  p.max_height = 0.0;
  EXPECT_FALSE(p.validate().empty());
  p = TabletopParams();
  p.tolerance = std::nan("");
  EXPECT_FALSE(p.validate().empty());
  p = TabletopParams();
  p.min_points = 0;
  EXPECT_FALSE(p.validate().empty());
  p = TabletopParams();
  p.top_band = 0.0;
  EXPECT_FALSE(p.validate().empty());
}

TEST(Tabletop, SqueezeAcrossElongatedObjectsAndBoxesTheFingersSpan) {
  const auto outline = [](double width, double length, double fill) {
    TabletopCluster c;
    c.width = width;
    c.length = length;
    c.fill = fill;
    return c;
  };
  // The pick executive's defaults: 1.5 times longer than wide, 86 % filled, 9 cm opening + 1.5 cm slack.
  const auto squeeze = [](const TabletopCluster& c) { return squeezeAcross(c, 1.5, 0.86, 0.105); };
  EXPECT_TRUE(squeeze(outline(0.080, 0.170, 0.95)));   // the lying tea box as the head sees it
  EXPECT_TRUE(squeeze(outline(0.055, 0.150, 0.70)));   // an eraser, ragged outline: elongated
  EXPECT_TRUE(squeeze(outline(0.070, 0.080, 0.92)));   // a nearly square box: filled
  EXPECT_FALSE(squeeze(outline(0.070, 0.072, 0.79)));  // a standing can: pi/4 filled, round
  EXPECT_FALSE(squeeze(outline(0.120, 0.200, 0.95)));  // wider than the opening: merged or unspannable
  EXPECT_TRUE(squeeze(outline(0.105, 0.200, 0.95)));   // at the limit
}

TEST(Tabletop, SqueezeYawWindowKeepsGyNearTheAxisEitherWay) {
  const Eigen::Vector3d axis(std::cos(0.3), std::sin(0.3), 0.0);  // the object's narrow side, 17 deg from world x
  const double max_angle = M_PI / 6;
  // Angle between a pose's Gy and the axis as a line (either sign).
  const auto off = [&](const Eigen::Isometry3d& pose) {
    const Eigen::Vector3d gy = pose.linear().col(1);
    return std::acos(std::min(1.0, std::abs(gy.dot(axis)) / gy.head<2>().norm()));
  };
  for (const double gy_yaw : {0.3, 0.3 + 0.4, 0.3 - 1.2, 0.3 + M_PI - 0.2, 0.3 + 1.5}) {
    // A top grasp (Gx down) whose Gy points at gy_yaw in the table plane.
    const Eigen::Vector3d gx(0, 0, -1), gy(std::cos(gy_yaw), std::sin(gy_yaw), 0);
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    grasp.linear() << gx, gy, gx.cross(gy);
    const auto [lo, hi] = squeezeYawWindow(grasp, axis, max_angle);
    EXPECT_NEAR(hi - lo, 2 * max_angle, 1e-12);
    EXPECT_LE(std::abs(0.5 * (lo + hi)), M_PI / 2 + 1e-12) << "the nearer of Gy's two ways along the axis";
    const auto turned = [&](double yaw) {
      Eigen::Isometry3d t = grasp;
      t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * grasp.linear();
      return t;
    };
    EXPECT_NEAR(off(turned(lo)), max_angle, 1e-9) << "Gy at " << gy_yaw;
    EXPECT_NEAR(off(turned(hi)), max_angle, 1e-9) << "Gy at " << gy_yaw;
    EXPECT_NEAR(off(turned(0.5 * (lo + hi))), 0.0, 1e-7) << "Gy at " << gy_yaw;
    // Zero (the grasp as it is) lies inside exactly when its Gy is already within the angle.
    EXPECT_EQ(lo <= 0.0 && 0.0 <= hi, off(grasp) <= max_angle) << "Gy at " << gy_yaw;
  }
}

TEST(Tabletop, TurnYawWindowBoundsTheTotalTurnFromThePregraspsHeading) {
  const double max_turn = 50.0 * M_PI / 180;
  const auto sideAt = [](double heading) {
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return g;
  };
  const auto headingOf = [](const Eigen::Isometry3d& g) { return std::atan2(g.linear()(1, 0), g.linear()(0, 0)); };
  for (const double pregrasp : {0.0, 1.5, -3.0}) {
    for (const double already : {0.0, -0.8, 0.6}) {
      // A grasp the global search turned already: the local search may turn it back, or on up to the bound.
      const Eigen::Isometry3d grasp = sideAt(pregrasp + already);
      const auto [lo, hi] = turnYawWindow(grasp, pregrasp, max_turn);
      for (const double yaw : {lo, hi}) {
        const double total = std::remainder(headingOf(sideAt(pregrasp + already + yaw)) - pregrasp, 2 * M_PI);
        EXPECT_NEAR(std::abs(total), max_turn, 1e-9) << pregrasp << " " << already;
      }
      EXPECT_EQ(lo <= 0.0 && 0.0 <= hi, std::abs(already) <= max_turn) << already;
    }
  }
  // pi: never narrower than the action's own [-pi, pi].
  const auto [lo, hi] = turnYawWindow(sideAt(0.4), 0.0, M_PI);
  EXPECT_DOUBLE_EQ(lo, -M_PI);
  EXPECT_DOUBLE_EQ(hi, M_PI);
}
