#include "grasp_adjust/cloud_fusion.h"
#include "grasp_adjust/gripper_model.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>

using namespace grasp_adjust;

namespace {

/// What a camera at @p origin sees of a table (z = 0, x, y in [0, 0.4]) and optionally a box standing on it: the
/// first hit of a ray per pixel of a 160 x 120 pinhole looking down at the table centre.
std::vector<Eigen::Vector3f> view(const Eigen::Vector3f& origin, bool box, const Eigen::Vector3f& box_min,
                                  const Eigen::Vector3f& box_max) {
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3f target(0.2f, 0.2f, 0.0f);
  const Eigen::Vector3f forward = (target - origin).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f down = forward.cross(right);
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const Eigen::Vector3f dir = (forward + right * ((u - 80) / 100.0f) + down * ((v - 60) / 100.0f)).normalized();
      float t = dir.z() < 0 ? -origin.z() / dir.z() : 1e9f;  // table plane
      if (box) {
        // Slab test against the box.
        float t0 = 0, t1 = 1e9f;
        for (int k = 0; k < 3; ++k) {
          const float a = (box_min[k] - origin[k]) / dir[k], b = (box_max[k] - origin[k]) / dir[k];
          t0 = std::max(t0, std::min(a, b));
          t1 = std::min(t1, std::max(a, b));
        }
        if (t0 <= t1 && t0 < t) t = t0;
      }
      const Eigen::Vector3f p = origin + t * dir;
      if (t < 1e8f && p.x() >= 0 && p.x() <= 0.4f && p.y() >= 0 && p.y() <= 0.4f) points.push_back(p);
    }
  return points;
}

int occupiedIn(const CloudFusion& f, const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  int n = 0;
  for (const auto& c : f.occupiedCentres()) n += (c.array() >= min.array()).all() && (c.array() <= max.array()).all();
  return n;
}

/// Number of voxels whose log-odds differ between two trees of the same resolution (both expanded to voxels), or
/// that only one of them knows.
int differingVoxels(octomap::OcTree a, octomap::OcTree b) {
  a.expand();
  b.expand();
  int differ = 0;
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    const octomap::OcTreeNode* n = b.search(it.getKey());
    differ += !n || std::abs(n->getLogOdds() - it->getLogOdds()) > 1e-5f;
  }
  if (a.getNumLeafNodes() != b.getNumLeafNodes()) differ += 1;
  return differ;
}

}  // namespace

TEST(CloudFusion, InsertionGivesOctomapsMapExactly) {
  for (const bool merge : {true, false}) {
    FusionParams p;
    p.merge_duplicates = merge;
    CloudFusion fusion(p);
    octomap::OcTree reference(p.resolution);
    reference.setProbHit(p.probability_hit);
    reference.setProbMiss(p.probability_miss);
    const Eigen::Vector3f lo(0.15f, 0.15f, 0.0f), hi(0.22f, 0.25f, 0.1f);
    // Three views, the last with a short range (points beyond it clear their ray only), the second of a moved box:
    // updates of known voxels, both ray kinds and the occupied-wins rule are all exercised.
    const struct {
      Eigen::Vector3f cam;
      Eigen::Vector3f shift;
      double range;
    } views[] = {{{0.2f, -0.1f, 0.3f}, {0, 0, 0}, 2.0},
                 {{-0.1f, 0.2f, 0.35f}, {0.05f, 0.02f, 0}, 2.0},
                 {{0.5f, 0.5f, 0.3f}, {0.05f, 0.02f, 0}, 0.45}};
    for (const auto& v : views) {
      const auto points = view(v.cam, true, lo + v.shift, hi + v.shift);
      fusion.insert(points, v.cam, v.range);
      octomap::Pointcloud scan;
      for (const auto& q : points) scan.push_back(q.x(), q.y(), q.z());
      reference.insertPointCloud(scan, octomap::point3d(v.cam.x(), v.cam.y(), v.cam.z()), v.range, false, merge);
    }
    ASSERT_GT(reference.getNumLeafNodes(), 1000u);
    EXPECT_EQ(differingVoxels(fusion.tree(), reference), 0) << "merge " << merge;
    EXPECT_EQ(differingVoxels(reference, fusion.tree()), 0) << "merge " << merge;
  }
}

TEST(CloudFusion, ClearingAlongRaysRemovesAMovedBox) {
  FusionParams p;
  p.workspace_min = Eigen::Vector3f(-0.05f, -0.05f, -0.02f).cast<double>();
  p.workspace_max = Eigen::Vector3f(0.45f, 0.45f, 0.3f).cast<double>();
  CloudFusion fusion(p);
  const Eigen::Vector3f a_min(0.10f, 0.10f, 0.0f), a_max(0.16f, 0.16f, 0.08f);  // the box first stands here
  const Eigen::Vector3f b_min(0.24f, 0.24f, 0.0f), b_max(0.30f, 0.30f, 0.08f);  // then here
  const Eigen::Vector3f cams[3] = {{0.2f, -0.2f, 0.45f}, {-0.2f, 0.2f, 0.45f}, {0.6f, 0.6f, 0.45f}};
  for (const auto& c : cams) fusion.insert(view(c, true, a_min, a_max), c, 2.0);
  const Eigen::Vector3f margin(0.004f, 0.004f, 0.004f);
  const int before = occupiedIn(fusion, a_min + Eigen::Vector3f(0, 0, 0.01f), a_max + margin);
  ASSERT_GT(before, 100) << "the box's surface is in the map";
  EXPECT_EQ(occupiedIn(fusion, b_min + Eigen::Vector3f(0, 0, 0.01f), b_max + margin), 0);
  // The box moves; the same cameras look again, a few times (each miss lowers the occupancy).
  for (int round = 0; round < 6; ++round)
    for (const auto& c : cams) fusion.insert(view(c, true, b_min, b_max), c, 2.0);
  EXPECT_LT(occupiedIn(fusion, a_min + Eigen::Vector3f(0, 0, 0.01f), a_max + margin), before / 20)
      << "the old box is still in the map";
  EXPECT_GT(occupiedIn(fusion, b_min + Eigen::Vector3f(0, 0, 0.01f), b_max + margin), 100) << "the new box is missing";
  EXPECT_TRUE(fusion.knownFree(Eigen::Vector3f(0.13f, 0.13f, 0.06f))) << "inside the old box's place: seen free";
}

TEST(CloudFusion, MergingDuplicatesGivesTheSameOccupiedCells) {
  FusionParams merged, plain;
  plain.merge_duplicates = false;
  CloudFusion a(merged), b(plain);
  const Eigen::Vector3f cam(0.2f, -0.1f, 0.3f), lo(0.15f, 0.15f, 0.0f), hi(0.22f, 0.25f, 0.1f);
  const auto points = view(cam, true, lo, hi);
  ASSERT_GT(points.size(), 5000u);
  a.insert(points, cam, 2.0);
  b.insert(points, cam, 2.0);
  const auto ca = a.occupiedCentres(), cb = b.occupiedCentres();
  ASSERT_GT(ca.size(), 500u);
  EXPECT_EQ(ca.size(), cb.size());
  int missing = 0;
  for (const auto& c : ca) missing += !b.occupied(c);
  EXPECT_EQ(missing, 0);
}

TEST(CloudFusion, RangeWorkspaceResetClearAndSave) {
  FusionParams p;
  p.workspace_max = Eigen::Vector3d(2.0, 1.0, 0.5);
  CloudFusion f(p);
  const Eigen::Vector3f o(0, 0, 0.4f);
  std::vector<Eigen::Vector3f> pts = {
      {0.3f, 0, 0}, {0.3f, 0, 1.5f} /* outside the workspace */, {1.9f, 0, 0} /* beyond range */, {NAN, 0, 0}};
  const InsertStats s = f.insert(pts, o, 1.0);
  EXPECT_EQ(s.points_in, 3u);
  EXPECT_EQ(s.points_used, 1u);
  EXPECT_TRUE(f.occupied({0.3f, 0, 0}));
  EXPECT_FALSE(f.occupied({1.9f, 0, 0}));
  const Eigen::Vector3f on_far_ray = o + 0.3f * (Eigen::Vector3f(1.9f, 0, 0) - o);
  EXPECT_TRUE(f.knownFree(on_far_ray)) << "the far point's ray clears up to the range";
  const std::string path = ::testing::TempDir() + "fusion_test.bt";
  std::string error;
  ASSERT_TRUE(f.save(path, error)) << error;
  octomap::OcTree loaded(path);
  EXPECT_EQ(loaded.getNumLeafNodes(), f.tree().getNumLeafNodes());
  std::remove(path.c_str());
  EXPECT_FALSE(f.save("/nonexistent_dir/x.bt", error));
  f.clearBox({0.28f, -0.02f, -0.02f}, {0.32f, 0.02f, 0.02f});
  EXPECT_FALSE(f.occupied({0.3f, 0, 0}));
  EXPECT_TRUE(f.knownFree({0.3f, 0, 0}));
  EXPECT_TRUE(f.knownFree(on_far_ray)) << "clearing a box keeps the rest";
  EXPECT_FALSE(f.knownFree({0.36f, 0.1f, 0.1f})) << "outside the box, unknown stays unknown";
  f.reset();
  EXPECT_EQ(f.tree().size(), 0u);
  FusionParams bad;
  bad.resolution = 0;
  EXPECT_THROW(CloudFusion{bad}, std::invalid_argument);
}

TEST(CloudFusion, MapPointsLeavesOutTheHandAndNaNsAndMovesTheRest) {
  const GripperModel hand;
  // The sensor 30 cm above the fingers' plane, over the pivot (behind the palm it would see nothing: the filter drops
  // what is seen through the hand); the map frame 1 m below the sensor.
  Eigen::Isometry3f hand_from_sensor = Eigen::Isometry3f::Identity();
  hand_from_sensor.translation() = Eigen::Vector3f(0.16f, 0.f, 0.3f);
  Eigen::Isometry3f map_from_sensor = Eigen::Isometry3f::Identity();
  map_from_sensor.translation() = Eigen::Vector3f(0.f, 0.f, 1.f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  auto addAtG = [&](float x, float y, float z) {
    const Eigen::Vector3f p = hand_from_sensor.inverse() * Eigen::Vector3f(x, y, z);
    cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  };
  addAtG(0.16f, 0.06f, 0.f);  // on the left finger: left out
  addAtG(0.16f, 0.f, 0.f);    // between the fingers: kept
  cloud.push_back(pcl::PointXYZ(std::nanf(""), 0.f, 0.f));
  pcl::PointCloud<pcl::PointXYZ> copy = cloud;
  const std::vector<Eigen::Vector3f> points = mapPoints(cloud, map_from_sensor, &hand, hand_from_sensor, 0.01f);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(points[0].isApprox(map_from_sensor * hand_from_sensor.inverse() * Eigen::Vector3f(0.16f, 0.f, 0.f)));
  // Without a hand model only the NaN goes.
  EXPECT_EQ(mapPoints(copy, map_from_sensor, nullptr, hand_from_sensor, 0.01f).size(), 2u);
}
