#include "pr2_sim_bullet/pressure_model.h"
#include "pr2_sim_bullet/urdf_loader.h"
#include "pr2_sim_bullet/world.h"

#include <gtest/gtest.h>
#include <reactive_tactile/fingertip_layout.h>

#include <cmath>
#include <memory>

using namespace pr2_sim_bullet;

namespace {

const std::string kGripperUrdf = std::string(URDF_DIR) + "/pr2_gripper.urdf";

/// Side-grasp orientation: G x along world x, G y along world y, G z up.
Eigen::Isometry3d palmAt(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

const char* kCanScene = R"(
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
objects:
  - name: soup_can
    shape: cylinder
    size: {diameter: 0.065, height: 0.10}
    mass: 0.305
    friction: 0.6
    pose: {xyz: [0.6, 0.0, 0.80]}
)";

/// Steps until the move ends or @p max_s simulated seconds pass.
MoveStatus::State runMove(World& w, double max_s) {
  const int steps = static_cast<int>(max_s / w.params().time_step);
  for (int i = 0; i < steps && w.moveStatus().state == MoveStatus::State::kMoving; ++i) w.step();
  return w.moveStatus().state;
}

void runFor(World& w, double s) { w.step(static_cast<int>(s / w.params().time_step)); }

std::unique_ptr<World> gripperWorld(const char* scene_text, const Eigen::Isometry3d& home) {
  auto w = std::make_unique<World>();
  w->setGripper(loadGripperUrdf(kGripperUrdf), home);
  if (scene_text) w->load(parseScene(scene_text, "test.yaml"));
  return w;
}

std::string urdfError(const std::string& xml) {
  try {
    parseGripperUrdf(xml, "bad.urdf");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(GripperUrdf, LoadsThePr2Gripper) {
  const GripperDescription g = loadGripperUrdf(kGripperUrdf);
  EXPECT_EQ(g.palm.name, "r_gripper_palm_link");
  EXPECT_EQ(g.fingers[0].link.name, "r_gripper_l_finger_tip_link");
  EXPECT_EQ(g.fingers[1].link.name, "r_gripper_r_finger_tip_link");
  EXPECT_NEAR(g.maxOpening(), 0.09, 1e-9);
  EXPECT_GT(g.fingers[0].axis.y(), 0.99);
  EXPECT_LT(g.fingers[1].axis.y(), -0.99);
  EXPECT_EQ(g.palm.collision.size(), 1u);
  // The stereo pair: 30 mm baseline along the left camera's image x, looking forward and down at the fingertips.
  const Eigen::Isometry3d left = g.frames.at("r_gripper_stereo_left_optical_frame");
  const Eigen::Isometry3d right = g.frames.at("r_gripper_stereo_right_optical_frame");
  const Eigen::Vector3d baseline = left.inverse() * right.translation();
  EXPECT_NEAR(baseline.x(), 0.03, 1e-6);
  EXPECT_NEAR(baseline.y(), 0.0, 1e-6);
  EXPECT_NEAR(baseline.z(), 0.0, 1e-6);
  EXPECT_TRUE(left.linear().isApprox(right.linear(), 1e-9));
  const Eigen::Vector3d tips_in_camera = left.inverse() * Eigen::Vector3d(0.17, 0.0, 0.0);
  EXPECT_GT(tips_in_camera.z(), 0.10) << "the fingertips lie beyond the 10 cm minimum range";
  EXPECT_LT(std::abs(tips_in_camera.x() / tips_in_camera.z()), 0.3) << "and near the middle of the view";
  EXPECT_LT(std::abs(tips_in_camera.y() / tips_in_camera.z()), 0.3);
  EXPECT_EQ(g.frames.count("r_gripper_projector_optical_frame"), 1u);
}

TEST(GripperUrdf, BadFilesNameTheProblem) {
  const std::string link = R"(<link name="tip"><inertial><mass value="0.1"/><inertia ixx="1" ixy="0" ixz="0"
      iyy="1" iyz="0" izz="1"/></inertial><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
      </link>)";
  const std::string palm = R"(<link name="palm"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0"
      iyy="1" iyz="0" izz="1"/></inertial><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
      </link>)";
  EXPECT_NE(urdfError("<robot name=").find("bad.urdf: not a valid URDF"), std::string::npos);
  EXPECT_NE(urdfError("<robot name='r'>" + palm + "</robot>").find("exactly two prismatic"), std::string::npos);
  const std::string no_geometry = R"(<robot name="r"><link name="palm"><inertial><mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)";
  EXPECT_NE(urdfError(no_geometry).find("link palm: has no collision geometry"), std::string::npos);
  const std::string mesh = R"(<robot name="r"><link name="palm"><inertial><mass value="1"/><inertia ixx="1"
      ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial><collision><geometry><mesh filename="x.stl"/></geometry>
      </collision></link></robot>)";
  EXPECT_NE(urdfError(mesh).find("link palm.collision[0]"), std::string::npos);
  const std::string same_way = "<robot name='r'>" + palm + link +
                               R"(<link name="tip2"><inertial><mass value="0.1"/><inertia ixx="1" ixy="0" ixz="0"
      iyy="1" iyz="0" izz="1"/></inertial><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
      </link>
      <joint name="a" type="prismatic"><parent link="palm"/><child link="tip"/><axis xyz="0 1 0"/>
        <limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint>
      <joint name="b" type="prismatic"><parent link="palm"/><child link="tip2"/><axis xyz="0 1 0"/>
        <limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint></robot>)";
  EXPECT_NE(urdfError(same_way).find("opposite directions"), std::string::npos);
  EXPECT_THROW(loadGripperUrdf("/nonexistent/gripper.urdf"), SceneError);
}

TEST(Hand, TracksAFreeMoveAndReachesIt) {
  auto world = gripperWorld(nullptr, palmAt(0.3, 0.0, 1.0));
  World& w = *world;
  EXPECT_NEAR(w.fingerStatus().gap, 0.09, 1e-3);
  Eigen::Isometry3d target = palmAt(0.5, 0.1, 1.05);
  target.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.startMove(target, 0.1, true);
  EXPECT_EQ(runMove(w, 5.0), MoveStatus::State::kReached);
  EXPECT_NEAR(w.time(), 0.229 / 0.1, 0.3);  // the straight line at the commanded speed
  EXPECT_LT((w.palmPose().translation() - target.translation()).norm(), 0.002);
  // Fingers: close fully on nothing, then open to 5 cm.
  w.commandFingers(0.0, 50);
  runFor(w, 3.0);
  EXPECT_TRUE(w.fingerStatus().reached);
  EXPECT_NEAR(w.fingerStatus().gap, 0.0, 1e-3);
  w.commandFingers(0.05, 50);
  runFor(w, 2.0);
  EXPECT_NEAR(w.fingerStatus().gap, 0.05, 1e-3);
  EXPECT_NEAR(w.fingerPosition(0), 0.025, 1e-3);
  EXPECT_NEAR(w.fingerPosition(1), 0.025, 1e-3);
}

TEST(Hand, GuardedMoveStopsOnTheTable) {
  // Top grasp orientation: G x pointing down.
  Eigen::Isometry3d home = palmAt(0.6, 0.0, 1.0);
  home.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto world = gripperWorld(R"(table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]})", home);
  World& w = *world;
  Eigen::Isometry3d down = home;
  down.translation().z() = 0.70;  // 5 cm into the table
  w.startMove(down, 0.05, true);
  EXPECT_EQ(runMove(w, 10.0), MoveStatus::State::kContact);
  EXPECT_EQ(w.moveStatus().contact_body, "table");
  // It pushes on a fingertip's end face (the tip link's box reaches 32 mm along its x).
  const MoveStatus& stop = w.moveStatus();
  EXPECT_TRUE(stop.contact_hand_link == "left fingertip" || stop.contact_hand_link == "right fingertip")
      << stop.contact_hand_link;
  EXPECT_NEAR(stop.contact_point_in_link.x(), 0.032, 0.002);
  // Fingertips (0.186 m ahead of the palm origin) stopped within a few mm of the table top.
  EXPECT_NEAR(w.palmPose().translation().z() - 0.186, 0.75, 0.005);
  // Without the guard the arm pushes with its force limit and the move ends blocked, not through the table.
  w.startMove(down, 0.05, false);
  EXPECT_EQ(runMove(w, 10.0), MoveStatus::State::kBlocked);
  EXPECT_GT(w.palmPose().translation().z() - 0.186, 0.745);
  EXPECT_EQ(w.moveStatus().contact_body, "table");
}

TEST(Hand, HoldsACanThroughLiftAndShake) {
  auto world = gripperWorld(kCanScene, palmAt(0.30, 0.0, 0.80));
  World& w = *world;
  w.startMove(palmAt(0.425, 0.0, 0.80), 0.05, false);
  ASSERT_EQ(runMove(w, 5.0), MoveStatus::State::kReached);
  w.commandFingers(0.0, 50);
  runFor(w, 2.5);
  const FingerStatus closed = w.fingerStatus();
  EXPECT_TRUE(closed.stalled);
  EXPECT_NEAR(closed.gap, 0.065, 0.003);
  EXPECT_GT(closed.effort, 20);
  EXPECT_FALSE(w.fingertipContacts().empty());
  const Eigen::Vector3d in_hand = w.palmPose().inverse() * w.objectPose("soup_can").translation();
  w.startMove(palmAt(0.425, 0.0, 0.90), 0.05, false);
  ASSERT_EQ(runMove(w, 5.0), MoveStatus::State::kReached);
  for (int i = 0; i < 3; ++i) {
    w.startMove(palmAt(0.425, 0.04, 0.90), 0.2, false);
    runMove(w, 2.0);
    w.startMove(palmAt(0.425, -0.04, 0.90), 0.2, false);
    runMove(w, 2.0);
  }
  w.startMove(palmAt(0.425, 0.0, 0.90), 0.2, false);
  runMove(w, 2.0);
  const Eigen::Vector3d after = w.palmPose().inverse() * w.objectPose("soup_can").translation();
  // Bullet's point contacts let a squeezed cylinder creep by a few mm (see the README); a lost can falls 10 cm.
  EXPECT_LT((after - in_hand).norm(), 0.015) << "the can slipped in the hand";
  EXPECT_GT(w.objectPose("soup_can").translation().z(), 0.89);
  bool left = false, right = false;
  for (const FingertipContact& c : w.fingertipContacts()) {
    (c.finger == 0 ? left : right) |= c.body == "soup_can";
  }
  EXPECT_TRUE(left && right) << "both pads should still touch the can";
  EXPECT_NEAR(w.fingerStatus().gap, 0.065, 0.004);
}

TEST(Hand, HoldsACanGraspedFromTheTopThroughTheLift) {
  // The pick executive's top grasp of the soup can: Gx down, the pads' palm end 1 cm below the can's top, 20 N,
  // closed straight (no reactive adjustment), centred and 5 mm off along Gz. (1 cm off, the can's side meets the
  // fingertips' 11.5 mm edge and the squeeze pushes it out along Gz: the reactive grasp's shift is for that.)
  const Eigen::Isometry3d down(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  for (const double offset : {0.0, 0.005}) {
    SCOPED_TRACE("offset along Gz " + std::to_string(offset));
    auto world = gripperWorld(kCanScene, Eigen::Translation3d(0.6 - offset, 0.0, 1.15) * down);
    World& w = *world;
    w.commandFingers(0.09, 20);
    runFor(w, 1.0);
    w.startMove(Eigen::Translation3d(0.6 - offset, 0.0, 0.996) * down, 0.1, true);
    runMove(w, 5.0);
    w.commandFingers(0.0, 20);
    runFor(w, 2.0);
    const double gap = w.fingerStatus().gap;
    const Eigen::Vector3d before = w.objectPose("soup_can").translation();
    w.startMove(Eigen::Translation3d(0.6 - offset, 0.0, 1.096) * down, 0.1, false);
    runMove(w, 5.0);
    runFor(w, 1.0);
    const Eigen::Vector3d after = w.objectPose("soup_can").translation();
    EXPECT_NEAR(gap, 0.065, 0.004) << "closed on the can";
    EXPECT_GT(after.z() - before.z(), 0.09) << "the can fell out on the 10 cm lift";
    EXPECT_NEAR(w.fingerStatus().gap, gap, 0.002);
  }
}

TEST(Hand, HoldsAHeavyCartonGraspedOffCentreFromTheTopThroughTheCarry) {
  // The clutter scenes' 0.98 kg milk carton (7 x 7 x 19.5 cm), a top grasp 4 cm deep, 1 cm off its axis along Gz,
  // squeezed with the pick executive's 50 N hold, lifted 20 cm and carried 65 cm sideways at 0.1 m/s. Without the
  // pads' friction anchors it creeps down out of the pads and falls (measured: 11 of 12 such cases); with them it
  // stays.
  const Eigen::Isometry3d down(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  const char* scene = R"(
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
objects:
  - name: milk_carton
    shape: box
    size: [0.07, 0.07, 0.195]
    mass: 0.98
    pose: {xyz: [0.61, 0.0, 0.8475]}
)";
  const double palm_z = 0.75 + 0.195 + 0.17 - 0.04;  // the pads' palm end (about 0.17 m along Gx) 4 cm into the top
  auto world = gripperWorld(scene, Eigen::Translation3d(0.6, 0.0, palm_z + 0.1) * down);
  World& w = *world;
  w.commandFingers(0.09, 20);
  runFor(w, 1.0);
  w.startMove(Eigen::Translation3d(0.6, 0.0, palm_z) * down, 0.05, false);
  runMove(w, 5.0);
  w.commandFingers(0.0, 20);
  runFor(w, 2.0);
  w.commandFingers(0.0, 50);
  runFor(w, 1.0);
  ASSERT_NEAR(w.fingerStatus().gap, 0.07, 0.003) << "closed on the carton";
  const double in_hand = (w.palmPose().inverse() * w.objectPose("milk_carton").translation()).x();
  w.startMove(Eigen::Translation3d(0.6, 0.0, palm_z + 0.2) * down, 0.1, false);
  runMove(w, 10.0);
  w.startMove(Eigen::Translation3d(0.6, -0.65, palm_z + 0.2) * down, 0.1, false);
  runMove(w, 20.0);
  runFor(w, 2.0);
  const double after = (w.palmPose().inverse() * w.objectPose("milk_carton").translation()).x();
  EXPECT_LT(after - in_hand, 0.02) << "the carton slid " << after - in_hand << " m down the pads";
  EXPECT_GT(w.objectPose("milk_carton").translation().z(), 0.95) << "the carton fell";
}

TEST(Hand, HoldsALyingBottleGraspedFromTheTopThroughTheLiftAndCarry) {
  // The piles' vitamin bottle (5 cm, 150 g) lying on the table, grasped from the top across its axis as the pick
  // executive does, squeezed at 50 N, lifted 10 cm and carried 30 cm along its axis. With one friction row per
  // contact (Bullet's default) it rolled out between the pads in 38 of 45 such grasps; with two it stays.
  const char* scene = R"(
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
objects:
  - name: vitamin_bottle
    shape: cylinder
    size: {diameter: 0.05, height: 0.09}
    mass: 0.15
    friction: 0.6
    pose: {xyz: [0.70, 0.11, 0.775], rpy: [1.5708, -0.6869, 1.5655]}
)";
  for (const double yaw : {-0.2, 0.0, 0.1}) {
    for (const double tips : {0.008, 0.014}) {  // m, fingertips above the table
      SCOPED_TRACE("yaw " + std::to_string(yaw) + ", tips " + std::to_string(tips));
      // Gx down, Gy (closing) across the bottle, which lies along world x.
      const Eigen::Isometry3d grasp = Eigen::Translation3d(0.71, 0.113, 0.75 + tips + 0.186) *
                                      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
      const Eigen::Isometry3d above = Eigen::Translation3d(0, 0, 0.1) * grasp;
      auto world = gripperWorld(scene, above);
      World& w = *world;
      w.startMove(grasp, 0.1, true);
      runMove(w, 5.0);
      w.commandFingers(0.0, 20);
      runFor(w, 2.0);
      w.commandFingers(0.0, 50);
      runFor(w, 1.0);
      // Closed on the bottle: 5 cm across, up to 5.2 cm on the slant, less the pads' give.
      ASSERT_GT(w.fingerStatus().gap, 0.043);
      ASSERT_LT(w.fingerStatus().gap, 0.053);
      const Eigen::Vector3d in_hand = w.palmPose().inverse() * w.objectPose("vitamin_bottle").translation();
      w.startMove(above, 0.1, false);
      runMove(w, 3.0);
      w.startMove(above * Eigen::Translation3d(0, 0, 0.3), 0.1, false);  // along G z, the bottle's axis
      runMove(w, 5.0);
      runFor(w, 1.0);
      const Eigen::Vector3d after = w.palmPose().inverse() * w.objectPose("vitamin_bottle").translation();
      EXPECT_LT((after - in_hand).norm(), 0.005) << "the bottle moved in the hand";
      EXPECT_GT(w.objectPose("vitamin_bottle").translation().z(), 0.86) << "the bottle fell";
    }
  }
}

TEST(Hand, PushingACanHighTipsItOver) {
  auto world = gripperWorld(kCanScene, palmAt(0.30, 0.0, 0.84));
  World& w = *world;
  w.commandFingers(0.0, 50);
  runFor(w, 2.0);
  // The closed fingertips hit the can 9 cm above the table and push on through where it stood.
  w.startMove(palmAt(0.52, 0.0, 0.84), 0.1, false);
  runMove(w, 5.0);
  runFor(w, 1.5);
  const Eigen::Vector3d axis = w.objectPose("soup_can").linear().col(2);
  EXPECT_GT(std::acos(std::abs(axis.z())), M_PI / 3) << "the can should lie on its side";
}

namespace {
/// Squeezes an upright box whose near face lies @p edge along the fingertips (tip frame x) and returns the pad forces
/// per row of each finger, with the raw readings and the untouched ones.
struct Squeeze {
  std::array<std::array<double, 5>, 2> row_force{};
  PressureReading touched, idle;
  std::array<int, 2> strongest{};  // pad cell with the largest force, per finger
};
Squeeze squeezeBox(double edge) {
  const double palm_x = 0.42, tip_origin = palm_x + 0.154;
  const std::string scene =
      "table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}\nobjects:\n"
      "  - {name: plate, shape: box, size: [0.10, 0.04, 0.08], mass: 0.2, pose: {xyz: [" +
      std::to_string(tip_origin + edge + 0.05) + ", 0.0, 0.79]}}\n";
  auto world = gripperWorld(scene.c_str(), palmAt(palm_x, 0.0, 0.79));
  World& w = *world;
  w.commandFingers(0.0, 30);
  runFor(w, 2.0);
  Squeeze out;
  PressureModel pads;
  out.idle = PressureModel().read({}, 0.0);  // same seed: the same baselines, untouched
  out.touched = pads.read(w.fingertipContacts(), 0.0);
  using reactive_tactile::FingertipLayout;
  for (int f = 0; f < 2; ++f) {
    double best = -1;
    for (int r = 0; r < 5; ++r) {
      for (int c = 0; c < 3; ++c) {
        const double force = pads.lastForces()[f][FingertipLayout::padCell(r, c)];
        out.row_force[f][r] += force;
        if (force > best) {
          best = force;
          out.strongest[f] = FingertipLayout::padCell(r, c);
        }
      }
    }
  }
  return out;
}
}  // namespace

TEST(PressurePads, ABoxPressedNearTheTipLightsOnlyTheTipRows) {
  // The box's near face 18 mm along the 32 mm fingertips: rows 0-2 (x = 26.5, 20.5, 14.5 mm) can feel it, rows 3 and
  // 4 (8.5 and 2.5 mm, towards the palm) cannot.
  const Squeeze s = squeezeBox(0.018);
  for (int f = 0; f < 2; ++f) {
    EXPECT_GT(s.row_force[f][0] + s.row_force[f][1] + s.row_force[f][2], 15.0) << "finger " << f;
    EXPECT_EQ(s.row_force[f][3] + s.row_force[f][4], 0.0) << "finger " << f;
    // Raw counts: the loaded cell rises far above its untouched reading; the back cell does not move.
    EXPECT_GT(s.touched[f][s.strongest[f]] - s.idle[f][s.strongest[f]], 1000) << "finger " << f;
    EXPECT_LT(std::abs(s.touched[f][0] - s.idle[f][0]), 50) << "finger " << f;
  }
}

TEST(PressurePads, ABoxDeepInTheHandLightsThePalmRowsToo) {
  const Squeeze s = squeezeBox(0.0);
  for (int f = 0; f < 2; ++f) {
    EXPECT_GT(s.row_force[f][3] + s.row_force[f][4], 3.0) << "finger " << f;
    EXPECT_GT(s.row_force[f][0] + s.row_force[f][1], 3.0) << "finger " << f;
  }
}

TEST(PressurePads, DeterministicBaselineDriftAndSaturation) {
  PressureModel a, b;
  EXPECT_EQ(a.read({}, 0.05), b.read({}, 0.05));
  FingertipContact hard;
  hard.finger = 1;
  hard.point = Eigen::Vector3d(0.0145, 0.015, 0.0);  // right pad, middle row, middle column
  hard.normal = Eigen::Vector3d(0, 1, 0);
  hard.force = 1000;  // far beyond the int16 range at 1600 counts per newton
  const PressureReading r = a.read({hard}, 0.05);
  EXPECT_EQ(r[1][reactive_tactile::FingertipLayout::padCell(2, 1)], 32767);
  EXPECT_NE(a.read({}, 10.0), b.read({}, 0.05)) << "baselines drift";
}

TEST(Hand, BadCommandsAndParametersAreRejectedAndTheHandKeepsItsState) {
  auto world = gripperWorld(nullptr, palmAt(0.3, 0.0, 1.0));
  World& w = *world;
  Eigen::Isometry3d skewed = palmAt(0.4, 0.0, 1.0);
  skewed.linear() *= 1.1;  // an unnormalised quaternion turned into a matrix
  EXPECT_THROW(w.startMove(skewed, 0.1, true), std::invalid_argument);
  EXPECT_THROW(w.startMove(palmAt(NAN, 0.0, 1.0), 0.1, true), std::invalid_argument);
  EXPECT_THROW(w.startMove(palmAt(0.4, 0.0, 1.0), 0.0, true), std::invalid_argument);
  EXPECT_THROW(w.commandFingers(NAN, 50), std::invalid_argument);
  EXPECT_THROW(w.commandFingers(0.02, -1), std::invalid_argument);
  EXPECT_EQ(w.moveStatus().state, MoveStatus::State::kIdle);
  runFor(w, 0.5);
  EXPECT_LT((w.palmPose().translation() - Eigen::Vector3d(0.3, 0.0, 1.0)).norm(), 1e-3);
  EXPECT_NEAR(w.fingerStatus().gap, 0.09, 1e-3);
  WorldParams three_rows;
  three_rows.friction_directions = 3;
  EXPECT_THROW(World(three_rows, HandParams()), std::invalid_argument);
  HandParams bad;
  bad.max_force = -1;
  try {
    World broken(WorldParams(), bad);
    ADD_FAILURE() << "a negative force limit was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("HandParams::max_force"), std::string::npos);
  }
  World plain;
  EXPECT_THROW(plain.palmPose(), std::logic_error) << "no gripper set";
}
