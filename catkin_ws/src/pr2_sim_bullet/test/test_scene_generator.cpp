#include "pr2_sim_bullet/scene_generator.h"
#include "pr2_sim_bullet/world.h"

#include <gtest/gtest.h>

using namespace pr2_sim_bullet;

TEST(SceneGenerator, SeededAndReproducible) {
  const SceneDescription a = generatePacked(7), b = generatePacked(7), c = generatePacked(8);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    EXPECT_EQ(a.objects[i].pose.matrix(), b.objects[i].pose.matrix());
  }
  bool differs = a.objects.size() != c.objects.size();
  for (size_t i = 0; !differs && i < a.objects.size(); ++i) {
    differs = !a.objects[i].pose.isApprox(c.objects[i].pose);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(generatePile(3).objects[2].pose.matrix(), generatePile(3).objects[2].pose.matrix());
}

TEST(SceneGenerator, PackedScenesAreUprightWithoutContact) {
  for (uint32_t seed = 0; seed < 10; ++seed) {
    SCOPED_TRACE(seed);
    GeneratorParams p;
    const SceneDescription s = generatePacked(seed, p);
    EXPECT_EQ(s.objects.size(), 5u);  // five fit easily in a 30 cm square
    World world;
    ASSERT_NO_THROW(world.load(s));  // no interpenetration at start
    world.step(240);
    for (const ObjectDescription& o : s.objects) {
      const Eigen::Isometry3d pose = world.objectPose(o.name);
      EXPECT_NEAR(pose.translation().z(), p.table.height + 0.5 * o.size.z(), 2e-3) << o.name;
      EXPECT_LT((pose.translation() - o.pose.translation()).norm(), 2e-3) << o.name << " moved: was it touching?";
      EXPECT_LT(std::abs(pose.translation().x() - p.region_centre.x()), 0.5 * p.region_size + 1e-9);
    }
  }
}

TEST(SceneGenerator, PilesSettleOnTheTableInTheRegion) {
  for (uint32_t seed = 0; seed < 5; ++seed) {
    SCOPED_TRACE(seed);
    GeneratorParams p;
    const SceneDescription s = generatePile(seed, p);
    EXPECT_GE(s.objects.size(), 4u);  // an object that keeps rolling away is left out
    World world;
    ASSERT_NO_THROW(world.load(s));
    world.step(240);  // 1 s: a lying can may still roll for a moment (rolling friction slows it)
    for (const ObjectDescription& o : s.objects) {
      const Eigen::Isometry3d pose = world.objectPose(o.name);
      EXPECT_GT(pose.translation().z(), p.table.height) << o.name;
      EXPECT_LT(pose.translation().z(), p.table.height + 0.3) << o.name << " did not fall";
      EXPECT_LE((pose.translation().head<2>() - p.region_centre).cwiseAbs().maxCoeff(),
                0.5 * p.region_size + p.spill_margin + 0.01)
          << o.name << " left the region";
      EXPECT_LT(world.objectLinearVelocity(o.name).norm(), 0.05) << o.name << " still moving";
    }
  }
}

TEST(SceneGenerator, ScenesWriteAndReadBackUnchanged) {
  const SceneDescription pile = generatePile(5);
  const SceneDescription back = parseScene(sceneToYaml(pile), "roundtrip.yaml");
  ASSERT_EQ(back.objects.size(), pile.objects.size());
  for (size_t i = 0; i < pile.objects.size(); ++i) {
    const ObjectDescription &a = pile.objects[i], &b = back.objects[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_TRUE(a.size.isApprox(b.size, 1e-8));
    EXPECT_NEAR(a.mass, b.mass, 1e-9);
    EXPECT_TRUE(a.pose.translation().isApprox(b.pose.translation(), 1e-8));
    // Settled poses come from Bullet in float, orthonormal to about 1e-7 only.
    EXPECT_TRUE(a.pose.linear().isApprox(b.pose.linear(), 1e-6)) << a.name;
  }
  EXPECT_DOUBLE_EQ(back.table.height, pile.table.height);
}
