#include "pr2_sim_bullet/scene.h"
#include "pr2_sim_bullet/world.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <cmath>

using namespace pr2_sim_bullet;

namespace {
const char* kBox = R"(
table: {height: 0.7, centre: [0.5, 0.0], size: [1.0, 0.6], friction: 0.5}
settle_time: 0.0
objects:
  - name: box
    shape: box
    size: [0.05, 0.06, 0.08]
    mass: 0.2
    pose: {xyz: [0.5, 0.0, 0.76], rpy: [0, 0, 0.3]}
  - name: can
    shape: cylinder
    size: {diameter: 0.065, height: 0.1}
    mass: 0.305
    friction: 0.7
    colour: [1, 0, 0]
    pose: {xyz: [0.65, 0.1, 0.75]}
)";

std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "bad.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Scene, ParsesFields) {
  const SceneDescription s = parseScene(kBox, "box.yaml");
  EXPECT_DOUBLE_EQ(s.table.height, 0.7);
  EXPECT_DOUBLE_EQ(s.table.size.y(), 0.6);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].shape, ShapeType::kBox);
  EXPECT_NEAR(s.objects[0].pose.translation().z(), 0.76, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(s.objects[0].pose.linear()).angle(), 0.3, 1e-9);
  EXPECT_EQ(s.objects[1].shape, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(s.objects[1].size.x(), 0.065);
  EXPECT_DOUBLE_EQ(s.objects[1].size.z(), 0.1);
  EXPECT_DOUBLE_EQ(s.objects[1].friction, 0.7);
}

TEST(Scene, ErrorsNameTheFileObjectAndField) {
  EXPECT_NE(errorOf("objects: [").find("bad.yaml: malformed YAML"), std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: cone, size: [1, 1, 1], pose: {xyz: [0, 0, 1]}}")
                .find("bad.yaml: objects[0] (a).shape: unknown shape 'cone'"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: box, size: [1, -1, 1], pose: {xyz: [0, 0, 1]}}")
                .find("objects[0] (a).size[1]: must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: box, size: [1, 1, 1], pose: {xyz: [0, .nan, 1]}}")
                .find("(a).pose.xyz[1]: not finite"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: cylinder, size: {diameter: 0.1}, pose: {xyz: [0, 0, 1]}}")
                .find("(a).size: a cylinder needs {diameter, height}"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: box, size: [1, 1, 1], pose: {xyz: [0, 0, 1]}, mas: 2}")
                .find("objects[0]: unknown field 'mas'"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: box, size: [1, 1, 1], pose: {xyz: [0, 0, 1]}}\n"
                    "  - {name: a, shape: box, size: [1, 1, 1], pose: {xyz: [0, 0, 3]}}")
                .find("objects[1] (a): duplicate name"),
            std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: a, shape: box, size: [1, 1, 1]}").find("(a): missing field 'pose'"),
            std::string::npos);
  EXPECT_THROW(loadSceneFile("/nonexistent/scene.yaml"), SceneError);
}

TEST(World, ObjectsRestOnTheTable) {
  World world;
  SceneDescription s = parseScene(kBox, "box.yaml");
  s.objects[0].pose.translation().z() = 0.7 + 0.04 + 0.02;  // dropped from 2 cm
  world.load(s);
  world.step(480);  // 2 s
  EXPECT_NEAR(world.objectPose("box").translation().z(), 0.7 + 0.04, 1e-3);
  EXPECT_NEAR(world.objectPose("can").translation().z(), 0.7 + 0.05, 1e-3);
  EXPECT_LT(world.objectLinearVelocity("box").norm(), 1e-3);
  // The can stays upright.
  EXPECT_GT(world.objectPose("can").linear()(2, 2), 0.999);
  EXPECT_NEAR(world.time(), 2.0, 1e-9);
  EXPECT_THROW(world.objectPose("nothing"), std::out_of_range);
}

TEST(World, DeterministicForTheSameScene) {
  SceneDescription s = parseScene(kBox, "box.yaml");
  s.objects[0].pose.translation().z() = 0.8;
  World a, b;
  a.load(s);
  b.load(s);
  a.step(300);
  b.step(300);
  EXPECT_EQ(a.objectPose("box").matrix(), b.objectPose("box").matrix());
  EXPECT_EQ(a.objectPose("can").matrix(), b.objectPose("can").matrix());
}

TEST(World, InterpenetratingSceneIsRejectedAndTheOldOneKept) {
  World world;
  world.load(parseScene(kBox, "box.yaml"));
  SceneDescription bad = parseScene(kBox, "overlap.yaml");
  bad.objects[1].pose.translation() = bad.objects[0].pose.translation() + Eigen::Vector3d(0.02, 0, 0);
  try {
    world.load(bad);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("overlap.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("box"), std::string::npos) << m;
    EXPECT_NE(m.find("can"), std::string::npos) << m;
  }
  EXPECT_EQ(world.scene().source, "box.yaml");
  EXPECT_NEAR(world.objectPose("can").translation().x(), 0.65, 1e-6);  // Bullet stores floats
  world.step(10);                                                      // still runs
}

TEST(World, LibraryScenesLoadAndSettleOnTheTable) {
  int count = 0;
  // scenes/ and its paper_clutter/ set (the 15 clutter scenes of the paper's experiment 3).
  for (const std::string sub : {"", "/paper_clutter"}) {
    const std::string dir = std::string(SCENES_DIR) + sub;
    DIR* d = opendir(dir.c_str());
    ASSERT_NE(d, nullptr) << dir;
    while (dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() < 5 || name.substr(name.size() - 5) != ".yaml") continue;
      ++count;
      SCOPED_TRACE(name);
      World world;
      const SceneDescription s = loadSceneFile(dir + "/" + name);
      ASSERT_NO_THROW(world.load(s));
      world.step(240);
      for (const ObjectDescription& o : s.objects) {
        const Eigen::Isometry3d p = world.objectPose(o.name);
        EXPECT_GT(p.translation().z(), s.table.height) << o.name;
        EXPECT_LT(world.objectLinearVelocity(o.name).norm(), 0.01) << o.name << " still moving";
      }
    }
    closedir(d);
  }
  EXPECT_GE(count, 5 + 15);
}

TEST(Scene, MeshObjectsAndTheirErrors) {
  const SceneDescription s = loadSceneFile(std::string(SCENES_DIR) + "/wedge_mesh.yaml");
  ASSERT_EQ(s.objects[0].shape, ShapeType::kMesh);
  EXPECT_NEAR(s.objects[0].size.x(), 0.08, 1e-6);
  EXPECT_NEAR(s.objects[0].size.z(), 0.04, 1e-6);
  EXPECT_EQ(s.objects[0].mesh->indices.size(), 8u * 3u);
  const std::string missing = errorOf(R"(
objects:
  - {name: cup, shape: mesh, file: /nonexistent/cup.stl, pose: {xyz: [0, 0, 1]}}
)");
  EXPECT_NE(missing.find("objects[0] (cup).file: cannot read mesh '/nonexistent/cup.stl'"), std::string::npos)
      << missing;
  EXPECT_NE(errorOf("objects:\n  - {name: cup, shape: mesh, pose: {xyz: [0, 0, 1]}}\n").find("missing field 'file'"),
            std::string::npos);
  const std::string empty = std::string(SCENES_DIR) + "/../test/data/empty.obj";
  EXPECT_NE(
      errorOf("objects:\n  - {name: e, shape: mesh, file: " + empty + ", pose: {xyz: [0, 0, 1]}}\n").find("(e).file"),
      std::string::npos);
  EXPECT_NE(errorOf("objects:\n  - {name: b, shape: box, size: [1, 1, 1], scale: 2, pose: {xyz: [0, 0, 1]}}\n")
                .find("belong to mesh and urdf objects"),
            std::string::npos);
}

TEST(Scene, UrdfObjectsTakeTheFirstLink) {
  const SceneDescription s = loadSceneFile(std::string(SCENES_DIR) + "/urdf_object.yaml");
  const ObjectDescription& mug = s.objects[0];
  EXPECT_EQ(mug.collision_parts.size(), 2u);
  EXPECT_EQ(mug.visual_parts.size(), 2u);
  EXPECT_DOUBLE_EQ(mug.mass, 0.25);
  EXPECT_NEAR(mug.colour.z(), 0.8, 1e-6);  // urdfdom keeps colours as float
  EXPECT_NEAR(mug.size.x(), 0.104, 1e-6);  // body plus handle
  EXPECT_NEAR(mug.size.z(), 0.095, 1e-6);
  World world;
  world.load(s);
  world.step(240);
  EXPECT_NEAR(world.objectPose("mug").translation().z(), 0.7975, 0.002) << "standing on the table";
  const std::string bare = std::string(SCENES_DIR) + "/../test/data/no_geometry.urdf";
  const std::string e =
      errorOf("objects:\n  - {name: ghost, shape: urdf, file: " + bare + ", pose: {xyz: [0, 0, 1]}}\n");
  EXPECT_NE(e.find("objects[0] (ghost).file"), std::string::npos) << e;
  EXPECT_NE(e.find("has no collision geometry"), std::string::npos) << e;
}

TEST(Scene, ConvexDecompositionKeepsAGrooveOpen) {
  // A ball dropped over the groove of a U channel: one hull closes the groove (the ball stays on top), the convex
  // decomposition keeps it open (the ball drops in).
  auto ballHeight = [](const std::string& collision) {
    const std::string mesh = std::string(SCENES_DIR) + "/../test/data/u_channel.obj";
    const std::string text =
        "table: {height: 0.75, centre: [0.5, 0.0], size: [1.0, 0.6]}\nobjects:\n"
        "  - {name: u, shape: mesh, file: " +
        mesh + ", collision: " + collision +
        ", mass: 1.0, pose: {xyz: [0.5, 0, 0.7705]}}\n"
        "  - {name: ball, shape: sphere, size: {diameter: 0.03}, mass: 0.02, pose: {xyz: [0.5, 0, 0.84]}}\n";
    World world;
    world.load(parseScene(text, "u.yaml"));
    world.step(480);
    return world.objectPose("ball").translation().z();
  };
  EXPECT_NEAR(ballHeight("hull"), 0.75 + 0.04 + 0.015, 0.004);
  // In the groove: well below the walls' top, above the table. (It rests about 5 mm lower than the groove floor's
  // 0.775 m: a known penetration of small spheres into HACD pieces, see the README.)
  const double in_groove = ballHeight("decomposition");
  EXPECT_LT(in_groove, 0.75 + 0.04 + 0.015 - 0.02);
  EXPECT_GT(in_groove, 0.75 + 0.015);
  const std::string mesh = std::string(SCENES_DIR) + "/meshes/wedge.obj";
  EXPECT_NE(
      errorOf("objects:\n  - {name: u, shape: mesh, file: " + mesh + ", collision: soft, pose: {xyz: [0, 0, 1]}}\n")
          .find("(u).collision: 'soft' is neither hull nor decomposition"),
      std::string::npos);
}

TEST(Scene, HollowCylindersKeepTheirHoleOpen) {
  // A roll of tape lying on the table and a ball dropped over its middle: a solid cylinder holds the ball on top,
  // the hollow one lets it through to the table.
  auto ballHeight = [](const std::string& size) {
    const std::string text =
        "table: {height: 0.75, centre: [0.5, 0.0], size: [1.0, 0.6]}\nobjects:\n"
        "  - {name: tape, shape: cylinder, size: {" +
        size +
        "}, mass: 0.3, pose: {xyz: [0.5, 0, 0.775]}}\n"
        "  - {name: ball, shape: sphere, size: {diameter: 0.04}, mass: 0.02, pose: {xyz: [0.5, 0, 0.85]}}\n";
    const SceneDescription scene = parseScene(text, "tape.yaml");
    World world;
    world.load(scene);
    world.step(480);
    EXPECT_NEAR(world.objectPose("tape").translation().z(), 0.775, 0.002) << size;
    return world.objectPose("ball").translation().z();
  };
  EXPECT_NEAR(ballHeight("diameter: 0.12, height: 0.05"), 0.75 + 0.05 + 0.02, 0.003);
  EXPECT_NEAR(ballHeight("diameter: 0.12, height: 0.05, inner_diameter: 0.076"), 0.75 + 0.02, 0.003);

  const SceneDescription s = parseScene(
      "objects:\n  - {name: t, shape: cylinder, size: {diameter: 0.12, height: 0.05, inner_diameter: 0.076}, "
      "pose: {xyz: [0, 0, 1]}}\n",
      "t.yaml");
  const ObjectDescription& tape = s.objects[0];
  EXPECT_DOUBLE_EQ(tape.inner_diameter, 0.076);
  ASSERT_EQ(tape.collision_parts.size(), static_cast<size_t>(kHollowCylinderSegments));
  EXPECT_EQ(tape.visual_parts.size(), tape.collision_parts.size());
  for (const ShapePart& part : tape.collision_parts) {
    // Every segment's inner face touches the inner circle and its outer face the outer one.
    const double r = part.origin.translation().head<2>().norm();
    EXPECT_NEAR(r - 0.5 * part.size.x(), 0.038, 1e-9);
    EXPECT_NEAR(r + 0.5 * part.size.x(), 0.06, 1e-9);
    EXPECT_DOUBLE_EQ(part.size.z(), 0.05);
  }
  const SceneDescription back = parseScene(sceneToYaml(s), "back.yaml");
  EXPECT_DOUBLE_EQ(back.objects[0].inner_diameter, 0.076);
  EXPECT_EQ(back.objects[0].collision_parts.size(), tape.collision_parts.size());

  const std::string too_wide = errorOf(
      "objects:\n  - {name: t, shape: cylinder, size: {diameter: 0.1, height: 0.05, inner_diameter: 0.1}, pose: "
      "{xyz: [0, 0, 1]}}\n");
  EXPECT_NE(too_wide.find("objects[0] (t).size.inner_diameter: must be less than the diameter"), std::string::npos)
      << too_wide;
  ObjectDescription box;
  box.shape = ShapeType::kBox;
  box.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  EXPECT_THROW(makeHollowCylinder(box, 0.05), SceneError);
}

TEST(Scene, BinDefaultsBesideTheTableAndCanBeMovedOrRemoved) {
  const SceneDescription s = parseScene(kBox, "box.yaml");
  ASSERT_TRUE(s.bin.enabled);
  EXPECT_NEAR(s.bin.centre.x(), 0.5, 1e-12);  // the table centre's x
  EXPECT_NEAR(s.bin.centre.y(), -(0.3 + 0.25), 1e-12);
  const SceneDescription moved =
      parseScene(std::string(kBox) + "bin: {centre: [1.5, 0.2], size: [0.3, 0.2], rim_height: 0.4, depth: 0.2}\n", "b");
  EXPECT_EQ(moved.bin.centre, Eigen::Vector2d(1.5, 0.2));
  EXPECT_EQ(moved.bin.size, Eigen::Vector2d(0.3, 0.2));
  EXPECT_FALSE(parseScene(std::string(kBox) + "bin: none\n", "b").bin.enabled);
  // Round trip through the writer keeps the bin.
  const SceneDescription back = parseScene(sceneToYaml(moved), "again");
  EXPECT_EQ(back.bin.centre, moved.bin.centre);
  EXPECT_DOUBLE_EQ(back.bin.depth, 0.2);
  EXPECT_FALSE(parseScene(sceneToYaml(parseScene(std::string(kBox) + "bin: none\n", "b")), "n").bin.enabled);
  EXPECT_NE(errorOf(std::string(kBox) + "bin: {depth: 0.6, rim_height: 0.5}\n").find("bin.depth"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kBox) + "bin: {colour: 1}\n").find("bin"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kBox) + "bin: yes\n").find("bin"), std::string::npos);
}

TEST(World, DroppedObjectsLandInTheBinOrOnTheFloor) {
  World world;
  SceneDescription s = parseScene(kBox, "box.yaml");
  const BinDescription& bin = s.bin;
  // The box falls from above the bin's middle, the can from beyond the table's far edge.
  s.objects[0].pose.translation() = Eigen::Vector3d(bin.centre.x(), bin.centre.y(), bin.rim_height + 0.2);
  s.objects[1].pose.translation() = Eigen::Vector3d(1.3, 0.0, 0.9);
  world.load(s);
  EXPECT_EQ(world.objectLocation("box"), ObjectLocation::kElsewhere);  // in the air
  world.step(480);
  const Eigen::Vector3d box = world.objectPose("box").translation();
  EXPECT_EQ(world.objectLocation("box"), ObjectLocation::kInBin) << box.transpose();
  EXPECT_NEAR(box.z(), bin.rim_height - bin.depth, 0.05) << "rests on the bin's bottom";
  EXPECT_EQ(world.objectLocation("can"), ObjectLocation::kElsewhere);
  EXPECT_LT(world.objectPose("can").translation().z(), 0.1) << "on the floor";
  EXPECT_GT(world.objectPose("can").translation().z(), 0.0);
  // An object on the table is on the table.
  World plain;
  plain.load(parseScene(kBox, "box.yaml"));
  plain.step(60);
  EXPECT_EQ(plain.objectLocation("can"), ObjectLocation::kOnTable);
  EXPECT_THROW(plain.objectLocation("nothing"), std::out_of_range);
}
