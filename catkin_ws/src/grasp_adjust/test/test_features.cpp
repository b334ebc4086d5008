#include "grasp_adjust/grasp_evaluator.h"
#include "grasp_adjust/prepared_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

using namespace grasp_adjust;

namespace {

pcl::PointNormal makePoint(float x, float y, float z, Eigen::Vector3f n) {
  pcl::PointNormal p;
  p.x = x;
  p.y = y;
  p.z = z;
  n.normalize();
  p.normal_x = n.x();
  p.normal_y = n.y();
  p.normal_z = n.z();
  return p;
}

PreparedCloud::Ptr rawCloud(const pcl::PointCloud<pcl::PointNormal>& c, bool has_table = false, double table = 0) {
  PrepareParams p;
  p.voxel_size = 0.0;  // keep every point: hand-computed values count them
  p.table_margin = 0.0;
  return std::make_shared<const PreparedCloud>(c, p, has_table, table, Region());
}

/// The hand-computed example: G = world, a point set with known boxes and normals.
pcl::PointCloud<pcl::PointNormal> handExample() {
  pcl::PointCloud<pcl::PointNormal> c;
  c.push_back(makePoint(0.16f, 0.01f, 0.005f, {0, 1, 0}));    // target, theta = 0 -> 1
  c.push_back(makePoint(0.16f, -0.01f, -0.005f, {0, 1, 1}));  // target, theta = 45 deg -> 0
  c.push_back(makePoint(0.18f, 0.03f, 0.01f, {1, 0, 0}));     // space only
  c.push_back(makePoint(0.15f, -0.03f, 0.009f, {1, 0, 0}));   // space only
  c.push_back(makePoint(0.15f, 0.03f, -0.009f, {1, 0, 0}));   // space only
  c.push_back(makePoint(0.10f, 0.0f, 0.0f, {1, 0, 0}));       // palm
  c.push_back(makePoint(0.16f, 0.05f, 0.0f, {1, 0, 0}));      // left finger
  c.push_back(makePoint(1.0f, 1.0f, 1.0f, {1, 0, 0}));        // far away
  pcl::PointNormal nan_point = makePoint(0.16f, 0.f, 0.f, {0, 1, 0});
  nan_point.x = std::numeric_limits<float>::quiet_NaN();
  c.push_back(nan_point);  // dropped by preparation
  return c;
}

}  // namespace

TEST(Features, HandComputedValues) {
  GraspEvaluator ev(GripperModel(), rawCloud(handExample()), PoseFrame(Eigen::Isometry3d::Identity(), {0.16, 0, 0}),
                    EvaluationParams());
  const Features f = ev.evaluate(PoseOffset());
  EXPECT_EQ(f.target_points, 2u);
  EXPECT_EQ(f.space_points, 5u);
  EXPECT_EQ(f.collision_points, 2u);
  EXPECT_NEAR(f.value[kPointCost], std::pow(2.0, 0.25), 1e-12);
  EXPECT_NEAR(f.value[kNormals], 1.0, 1e-6);
  // Quadrants (y >= 0, z >= 0): q0 = 1, q1 = 1, q2 = 1, q3 = 2 -> 1/2 * min(5, 20).
  EXPECT_NEAR(f.value[kSymmetry], 2.5, 1e-12);
  // Centroid (0.16, 0.006, 0.002) against the palm front centre (0.138, 0, 0).
  EXPECT_NEAR(f.value[kCentroidError], std::sqrt(0.022 * 0.022 + 0.006 * 0.006 + 0.002 * 0.002), 1e-6);
  EXPECT_DOUBLE_EQ(f.value[kCollisionCount], 2.0);
  EXPECT_DOUBLE_EQ(f.value[kTranslationCost], 0.0);
  EXPECT_DOUBLE_EQ(f.value[kRotationCost], 0.0);
  EXPECT_NEAR(f.opening, 2 * 0.03 + 0.02, 1e-6);
  const FeatureWeights w;
  EXPECT_NEAR(ev.cost(f), -0.01 * std::pow(2.0, 0.25) - 0.3 * 1.0 - 0.1 * 2.5 + 10 * f.value[kCentroidError] + 2.0,
              1e-9);
  EXPECT_EQ(ev.evaluateBruteForce(PoseOffset()).value, f.value);
}

TEST(Features, TranslationAndRotationCosts) {
  GraspEvaluator ev(GripperModel(), rawCloud(handExample()), PoseFrame(Eigen::Isometry3d::Identity(), {0.16, 0, 0}),
                    EvaluationParams());
  PoseOffset s;
  s.translation = Eigen::Vector3d(0.01, -0.02, 0.0);
  s.yaw = -0.3;
  const Features f = ev.evaluate(s);
  EXPECT_NEAR(f.value[kTranslationCost], 0.0005, 1e-12);
  EXPECT_NEAR(f.value[kRotationCost], std::pow(0.3 / M_PI_2, 10), 1e-15);
  s.yaw = M_PI_2;
  EXPECT_NEAR(ev.evaluate(s).value[kRotationCost], 1.0, 1e-12);
  s.yaw = 2 * M_PI;  // a full turn is no rotation
  EXPECT_NEAR(ev.evaluate(s).value[kRotationCost], 0.0, 1e-12);
}

TEST(Features, EmptyHandAndTablePenetration) {
  pcl::PointCloud<pcl::PointNormal> far;
  far.push_back(makePoint(5.f, 5.f, 5.f, {0, 0, 1}));
  // Gripper G = world: the palm reaches down to z = -0.026, the fingers to -0.0115; table at z = 0.
  GraspEvaluator ev(GripperModel(), rawCloud(far, true, 0.0), PoseFrame(Eigen::Isometry3d::Identity(), {0.16, 0, 0}),
                    EvaluationParams());
  const Features f = ev.evaluate(PoseOffset());
  EXPECT_FALSE(f.touchesCloud());
  EXPECT_DOUBLE_EQ(f.value[kPointCost], 0.0);
  EXPECT_DOUBLE_EQ(f.value[kSymmetry], 0.0);
  EXPECT_NEAR(f.value[kCentroidError], 0.185 - 0.138, 1e-6);  // as if the object sat at the fingertips
  EXPECT_NEAR(f.table_penetration, 0.026, 1e-6);
  EXPECT_NEAR(f.value[kCollisionCount], 10.0 * 26.0, 1e-3);
  PoseOffset up;
  up.translation.z() = 0.03;
  EXPECT_DOUBLE_EQ(ev.evaluate(up).table_penetration, 0.0);
}

namespace {
/// Points on a 1 mm lattice offset by 0.25 mm: at least 0.25 mm from every box face (all faces lie on 0.5 mm),
/// so float rounding of a transform never moves a point across a face.
pcl::PointCloud<pcl::PointNormal> latticeCloud(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ix(20, 200), iy(-90, 90), iz(-40, 40);
  std::normal_distribution<float> nd;
  pcl::PointCloud<pcl::PointNormal> c;
  for (int i = 0; i < n; ++i) {
    c.push_back(makePoint(ix(rng) * 1e-3f + 2.5e-4f, iy(rng) * 1e-3f + 2.5e-4f, iz(rng) * 1e-3f + 2.5e-4f,
                          Eigen::Vector3f(nd(rng), nd(rng), nd(rng))));
  }
  return c;
}
}  // namespace

TEST(Features, InvariantUnderMovingCloudAndPoseTogether) {
  const pcl::PointCloud<pcl::PointNormal> base = latticeCloud(7, 4000);
  GraspEvaluator ev0(GripperModel(), rawCloud(base), PoseFrame(Eigen::Isometry3d::Identity(), {0.16, 0, 0}),
                     EvaluationParams());
  const Features f0 = ev0.evaluate(PoseOffset());
  ASSERT_GT(f0.target_points, 10u);
  ASSERT_GT(f0.collision_points, 10u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    pcl::PointCloud<pcl::PointNormal> moved = base;
    for (auto& p : moved) {
      const Eigen::Vector3d q = t * Eigen::Vector3d(p.x, p.y, p.z);
      const Eigen::Vector3d n = t.linear() * Eigen::Vector3d(p.normal_x, p.normal_y, p.normal_z);
      p = makePoint(float(q.x()), float(q.y()), float(q.z()), n.cast<float>());
    }
    GraspEvaluator ev(GripperModel(), rawCloud(moved), PoseFrame(t, {0.16, 0, 0}), EvaluationParams());
    const Features f = ev.evaluate(PoseOffset());
    EXPECT_EQ(f.target_points, f0.target_points);
    EXPECT_EQ(f.space_points, f0.space_points);
    EXPECT_EQ(f.collision_points, f0.collision_points);
    for (int i = 0; i < kNumFeatures; ++i) EXPECT_NEAR(f.value[i], f0.value[i], 1e-4) << "feature " << i;
  }
}

TEST(Features, FastEvaluatorEqualsBruteForceOnRandomClouds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.25f, 0.25f);
  std::normal_distribution<float> nd;
  std::uniform_real_distribution<double> step(-1, 1);
  for (int cloud_seed = 0; cloud_seed < 3; ++cloud_seed) {
    pcl::PointCloud<pcl::PointNormal> c;
    for (int i = 0; i < 20000; ++i) {
      c.push_back(makePoint(u(rng) + 0.16f, u(rng), u(rng), Eigen::Vector3f(nd(rng), nd(rng), nd(rng))));
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.4 * cloud_seed, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    GraspEvaluator ev(GripperModel(), rawCloud(c), PoseFrame(pose, {0.16, 0, 0}), EvaluationParams());
    PoseOffset s;
    for (int k = 0; k < 300; ++k) {
      // A random walk of the size of descent probes, so the cache is both reused and rebuilt.
      s.translation += 0.004 * Eigen::Vector3d(step(rng), step(rng), step(rng));
      if (k % 10 == 0) s.yaw += 0.06 * step(rng);
      const Features fast = ev.evaluate(s);
      const Features slow = ev.evaluateBruteForce(s);
      ASSERT_EQ(fast.target_points, slow.target_points) << k;
      ASSERT_EQ(fast.space_points, slow.space_points) << k;
      ASSERT_EQ(fast.collision_points, slow.collision_points) << k;
      ASSERT_EQ(fast.value, slow.value) << k;
      ASSERT_EQ(fast.opening, slow.opening) << k;
    }
    // Views are both reused (one per yaw, the yaw changes every tenth pose) and built, and evaluate() visits only
    // a part of the cloud.
    EXPECT_GT(ev.viewsBuilt(), 10u);
    EXPECT_LT(ev.viewsBuilt(), 60u);
    EXPECT_LT(ev.lastVisited(), c.size() / 2);
  }
}

TEST(Features, KernelCountsMatchTheModelsOwnBoxTestForSharedAndUnsharedFingerLimits) {
  // The kernel shares the x and z comparisons of fingers and space box when their limits agree (the PR2 model);
  // a model whose left finger is taller takes the general path. Both must count what GripperModel::pointsInBox finds.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.12f, 0.12f);
  pcl::PointCloud<pcl::PointNormal> c;
  for (int i = 0; i < 20000; ++i) c.push_back(makePoint(u(rng) + 0.16f, u(rng), u(rng), Eigen::Vector3f(0, 1, 0)));
  GripperModel tall;
  Box finger = tall.box(BoxId::kLeftFinger);
  finger.min.z() -= 0.01f;
  finger.max.z() += 0.01f;
  tall.setBox(BoxId::kLeftFinger, finger);
  for (const GripperModel& model : {GripperModel(), tall}) {
    GraspEvaluator ev(model, rawCloud(c), PoseFrame(Eigen::Isometry3d::Identity(), {0.16, 0, 0}), EvaluationParams());
    PoseOffset s;
    for (int k = 0; k < 20; ++k) {
      s.translation = Eigen::Vector3d(0.003 * k - 0.03, 0.002 * k - 0.02, 0.001 * k);
      s.yaw = 0.05 * k;
      std::set<int> collision, space, target;
      for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
        for (int i : ev.pointsInBox(s, id)) collision.insert(i);
      }
      for (int i : ev.pointsInBox(s, BoxId::kSpace)) {
        if (!collision.count(i)) space.insert(i);
      }
      for (int i : ev.pointsInBox(s, BoxId::kTarget)) {
        if (space.count(i)) target.insert(i);
      }
      const Features f = ev.evaluate(s);
      EXPECT_EQ(f.collision_points, collision.size()) << k;
      EXPECT_EQ(f.space_points, space.size()) << k;
      EXPECT_EQ(f.target_points, target.size()) << k;
      EXPECT_GT(collision.size() + space.size(), 0u);
    }
  }
}

TEST(PreparedCloud, HandPointsAreRemovedAndTheRestKept) {
  const GripperModel model;
  // Sensor 30 cm above the fingers' plane, over the pivot: no line of sight to these points crosses the hand (the
  // next test has those). Only its position matters.
  Eigen::Isometry3f gripper_from_sensor = Eigen::Isometry3f::Identity();
  gripper_from_sensor.translation() = Eigen::Vector3f(0.16f, 0.f, 0.3f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  auto addAtG = [&](float x, float y, float z) {  // a point given in G, stored in the sensor frame
    const Eigen::Vector3f s = gripper_from_sensor.inverse() * Eigen::Vector3f(x, y, z);
    cloud.push_back(pcl::PointXYZ(s.x(), s.y(), s.z()));
  };
  addAtG(0.16f, 0.06f, 0.f);      // on the left finger
  addAtG(0.16f, -0.06f, 0.005f);  // on the right finger
  addAtG(0.190f, 0.06f, 0.f);     // 5 mm past the fingertip: inside the 1 cm padding
  addAtG(0.16f, 0.f, 0.f);        // between the fingers: an object, kept
  addAtG(0.30f, 0.06f, 0.f);      // far ahead of the left finger, kept
  cloud.push_back(pcl::PointXYZ(std::nanf(""), 0.f, 0.f));
  EXPECT_EQ(removeHandPoints(cloud, model, gripper_from_sensor, 0.01f), 3u);
  EXPECT_FALSE(std::isfinite(cloud[0].x));
  EXPECT_FALSE(std::isfinite(cloud[1].x));
  EXPECT_FALSE(std::isfinite(cloud[2].x));
  EXPECT_TRUE(std::isfinite(cloud[3].x));
  EXPECT_TRUE(std::isfinite(cloud[4].x));
  EXPECT_EQ(cloud.size(), 6u) << "organised clouds keep their size";
  EXPECT_EQ(removeHandPoints(cloud, model, gripper_from_sensor, 0.f), 0u) << "already removed";
}

TEST(PreparedCloud, PointsSeenThroughTheHandAreRemoved) {
  const GripperModel model;
  // The gripper camera's mount (pr2_sim_bullet's URDF): 5 cm along Gx, 10 cm above the palm's centre plane, looking
  // down past the palm's front edge. Only the position matters here.
  Eigen::Isometry3f gripper_from_sensor = Eigen::Isometry3f::Identity();
  gripper_from_sensor.translation() = Eigen::Vector3f(0.05f, 0.015f, 0.1f);
  const Eigen::Vector3f eye = gripper_from_sensor.translation();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  auto addAtG = [&](const Eigen::Vector3f& g) {
    const Eigen::Vector3f s = gripper_from_sensor.inverse() * g;
    cloud.push_back(pcl::PointXYZ(s.x(), s.y(), s.z()));
  };
  const Eigen::Vector3f left_tip(0.175f, 0.059f, 0.f), palm_front(0.13f, 0.f, 0.02f);
  addAtG(eye + 2.f * (left_tip - eye));     // behind the left fingertip: a false match (the phantom case)
  addAtG(eye + 1.5f * (palm_front - eye));  // behind the palm
  // Kept: on the optical axis, seen between the fingertips; between the fingertips, over the palm's front edge;
  // beside the left fingertip.
  const std::array<Eigen::Vector3f, 3> in_view{Eigen::Vector3f(0.257f, 0.015f, -0.04f),
                                               Eigen::Vector3f(0.18f, 0.f, 0.f), Eigen::Vector3f(0.20f, 0.09f, 0.f)};
  for (const Eigen::Vector3f& g : in_view) addAtG(g);
  for (const Eigen::Vector3f& g : in_view) {
    for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger})
      ASSERT_FALSE(model.box(id).intersectsSegment(eye, g)) << "the test's premise: in plain view";
  }
  EXPECT_EQ(removeHandPoints(cloud, model, gripper_from_sensor, 0.f), 2u);
  EXPECT_FALSE(std::isfinite(cloud[0].x));
  EXPECT_FALSE(std::isfinite(cloud[1].x));
  EXPECT_TRUE(std::isfinite(cloud[2].x));
  EXPECT_TRUE(std::isfinite(cloud[3].x));
  EXPECT_TRUE(std::isfinite(cloud[4].x));

  // What hides is the links' true extent (sightBox), not the larger collision boxes: a point seen just outside the
  // real left finger but behind its collision box is kept with the package's sight boxes.
  {
    const GripperModel sighted = GripperModel::fromYamlString(
        "sight: {left_finger: {min: [0.130, 0.045, -0.0115], max: [0.186, 0.060, 0.0115]}}");
    const Eigen::Vector3f beside(0.175f, 0.068f, 0.f);  // in the collision box's outer 1.5 cm, beside the real finger
    ASSERT_TRUE(model.box(BoxId::kLeftFinger).contains(beside));
    ASSERT_FALSE(sighted.sightBox(BoxId::kLeftFinger).contains(beside));
    pcl::PointCloud<pcl::PointXYZ> behind;
    const Eigen::Vector3f s = gripper_from_sensor.inverse() * (eye + 1.5f * (beside - eye));
    behind.push_back(pcl::PointXYZ(s.x(), s.y(), s.z()));
    pcl::PointCloud<pcl::PointXYZ> copy = behind;
    EXPECT_EQ(removeHandPoints(copy, model, gripper_from_sensor, 0.f), 1u) << "behind the collision box";
    EXPECT_EQ(removeHandPoints(behind, sighted, gripper_from_sensor, 0.f), 0u) << "beside the real finger";
  }

  // A sensor inside a box (a wrong mount or model) does not blank its whole view: that box hides nothing.
  gripper_from_sensor.translation() = Eigen::Vector3f(0.10f, 0.f, 0.f);  // in the palm box
  cloud.clear();
  addAtG(Eigen::Vector3f(0.16f, 0.f, 0.f));
  addAtG(Eigen::Vector3f(0.30f, 0.f, 0.f));
  addAtG(Eigen::Vector3f(0.30f, 0.12f, 0.f));  // behind the left finger from there
  EXPECT_EQ(removeHandPoints(cloud, model, gripper_from_sensor, 0.f), 1u);
  EXPECT_TRUE(std::isfinite(cloud[0].x));
  EXPECT_TRUE(std::isfinite(cloud[1].x));
  EXPECT_FALSE(std::isfinite(cloud[2].x));
}

TEST(PreparedCloud, HandFilterMatchesThePerPointTests) {
  // removeHandPoints works on blocks of points for speed; it must remove exactly the points that Box::contains
  // (padded collision boxes) and Box::intersectsSegment (sight boxes, from the sensor) say, block remainders and
  // non-finite points included. Random points around the hand, seen from the gripper camera's mount and from inside the
  // palm; sight boxes narrower than the collision boxes (the package's), so the two tests see different boxes.
  const GripperModel model = GripperModel::fromYamlString(
      "sight: {palm: {min: [0.040, -0.045, -0.026], max: [0.138, 0.045, 0.026]},"
      " left_finger: {min: [0.130, 0.045, -0.0115], max: [0.186, 0.060, 0.0115]},"
      " right_finger: {min: [0.130, -0.060, -0.0115], max: [0.186, -0.045, 0.0115]}}");
  const float padding = 0.01f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> ux(-0.05f, 0.45f), uy(-0.15f, 0.15f), uz(-0.15f, 0.25f);
  std::uniform_int_distribution<int> pick(0, 99);
  for (const Eigen::Vector3f& eye : {Eigen::Vector3f(0.05f, 0.015f, 0.1f), Eigen::Vector3f(0.10f, 0.f, 0.f)}) {
    Eigen::Isometry3f gripper_from_sensor = Eigen::Isometry3f::Identity();
    gripper_from_sensor.translation() = eye;
    gripper_from_sensor.linear() =
        (Eigen::AngleAxisf(-1.5708f, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(-2.1642f, Eigen::Vector3f::UnitX()))
            .toRotationMatrix();
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::vector<bool> expected;
    size_t inside = 0, behind = 0, kept = 0;
    for (int i = 0; i < 5000; ++i) {  // not a multiple of the block size (256)
      const int kind = pick(rng);
      if (kind < 3) {  // NaN or infinite: never counted
        const float bad = kind == 0 ? std::nanf("") : std::numeric_limits<float>::infinity();
        cloud.push_back(pcl::PointXYZ(bad, 0.1f, 0.2f));
        expected.push_back(false);
        continue;
      }
      const Eigen::Vector3f g(ux(rng), uy(rng), uz(rng));
      bool in = false, hidden = false;
      for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
        in = in || model.box(id).inflated(padding).contains(g);
        const Box& sight = model.sightBox(id);
        hidden = hidden || (!sight.contains(eye) && sight.intersectsSegment(eye, g));
      }
      inside += in;
      behind += !in && hidden;
      kept += !in && !hidden;
      const Eigen::Vector3f p = gripper_from_sensor.inverse() * g;
      cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      expected.push_back(in || hidden);
    }
    ASSERT_GT(inside, 50u) << "the test's premise: every kind of point is common";
    ASSERT_GT(behind, 50u);
    ASSERT_GT(kept, 50u);
    const pcl::PointCloud<pcl::PointXYZ> before = cloud;
    EXPECT_EQ(removeHandPoints(cloud, model, gripper_from_sensor, padding), inside + behind);
    size_t mismatches = 0;
    for (size_t i = 0; i < cloud.size(); ++i) {
      const bool removed = std::isfinite(before[i].x) && !std::isfinite(cloud[i].x);
      const bool unchanged = before[i].getVector3fMap() == cloud[i].getVector3fMap() ||
                             (!std::isfinite(before[i].x) && !std::isfinite(cloud[i].x));
      if (removed != expected[i] || (!removed && !unchanged)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u) << "eye at " << eye.transpose();
  }
}

TEST(PreparedCloud, IsolatedPointsAreDroppedWhenAsked) {
  // A 4 x 4 cm patch sampled every 3 mm (a voxelised surface) and three specks far from it and from each other.
  pcl::PointCloud<pcl::PointNormal> world;
  auto add = [&](float x, float y, float z) {
    pcl::PointNormal p;
    p.x = x;
    p.y = y;
    p.z = z;
    p.normal_x = p.normal_y = 0.f;
    p.normal_z = 1.f;
    world.push_back(p);
  };
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 14; ++j) add(0.003f * i, 0.003f * j, 0.05f);
  add(0.2f, 0.f, 0.05f);
  add(0.f, 0.2f, 0.08f);
  add(-0.2f, -0.2f, 0.02f);
  PrepareParams params;
  params.voxel_size = 0.0;
  const PreparedCloud plain(world, params, true, 0.0, Region());
  EXPECT_EQ(plain.size(), 14u * 14u + 3u) << "off by default";
  params.outlier_min_neighbours = 3;
  const PreparedCloud filtered(world, params, true, 0.0, Region());
  EXPECT_EQ(filtered.size(), 14u * 14u) << "the patch stays whole, corners included";
  EXPECT_EQ(filtered.stats().outliers, 3u);
}
