// The pick executive on the whole simulated stack, one scene after another (rostest: test/sim_scenarios.test):
// a SIDE pickup of the upright tea box (up to three tries), the same behind a soup can with AIMED_OBJECT (the box is
// taken, not the can), a pregrasp that looks past the table's edge (ends at the first search, no hang), clear_table on
// a three-object scene (all three end in the bin), and clear_table with AUTO pregrasps from the head cloud on objects
// beyond the fixed pregrasp's reach, and the paper's figure 2 (a grasp planned on the head's view collides with a part
// the head cannot see; planned on the multi-view map it does not). The simulator's ground truth (get_object_poses)
// judges the outcome; the executive never sees it.
#include <actionlib/client/simple_action_client.h>
#include <grasp_adjust/AdjustGraspAction.h>
#include <grasp_adjust/gripper_model.h>
#include <gtest/gtest.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pick_executive/ClearTableAction.h>
#include <pick_executive/PickupAction.h>
#include <pick_executive/pick_core.h>
#include <pick_executive/tabletop.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <pr2_sim_bullet/LoadScene.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <tf2_sensor_msgs/tf2_sensor_msgs.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using PickupClient = actionlib::SimpleActionClient<pick_executive::PickupAction>;
using ClearClient = actionlib::SimpleActionClient<pick_executive::ClearTableAction>;
using pr2_sim_bullet::GetObjectPoses;

GetObjectPoses::Response groundTruth() {
  GetObjectPoses srv;
  EXPECT_TRUE(ros::service::call("get_object_poses", srv));
  return srv.response;
}

/// Sends @p goal and waits at most @p wall_timeout wall seconds; false (goal cancelled) when it did not finish.
template <class Client, class Goal>
bool sendAndWait(Client& client, const Goal& goal, double wall_timeout) {
  client.sendGoal(goal);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (client.getState().isDone()) return client.getResult() != nullptr;
    ros::WallDuration(0.01).sleep();
  }
  client.cancelGoal();
  return false;
}

void printPhases(const pick_executive::PickupResult& r) {
  std::printf("  pickup: %s (%d: %s)\n", r.success ? "success" : "failure", r.error_code, r.error_message.c_str());
  for (size_t i = 0; i < r.phase_names.size() && i < r.phase_times.size(); ++i)
    std::printf("    %-22s %.2f s\n", r.phase_names[i].c_str(), r.phase_times[i]);
}

class SimScenarios : public ::testing::Test {
 protected:
  void SetUp() override {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60);
    while ((!pickup_.isServerConnected() || !clear_.isServerConnected()) && ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    ASSERT_TRUE(pickup_.isServerConnected()) << "no pickup server";
    ASSERT_TRUE(clear_.isServerConnected()) << "no clear_table server";
    ASSERT_TRUE(ros::service::waitForService("load_scene", ros::Duration(60)));
    ASSERT_TRUE(ros::service::waitForService("get_object_poses", ros::Duration(60)));
    // Goals stamped 0 (no /clock yet) would be dropped by the server as older than its last goal.
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30);
    while (ros::Time::now().isZero() && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
    ASSERT_FALSE(ros::Time::now().isZero()) << "no /clock";
  }

  void load(const std::string& scene) {
    pr2_sim_bullet::LoadScene srv;
    srv.request.path = ros::package::getPath("pr2_sim_bullet") + "/scenes/" + scene;
    ASSERT_TRUE(ros::service::call("load_scene", srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
  }

  /// clear_table with @p pregrasp on spread_top_2.yaml: both objects must end in the bin and the clearing stop
  /// CLEARED because the head sees nothing left.
  void clearSpreadTop2(uint8_t pregrasp);

  PickupClient pickup_{"pickup", true};
  ClearClient clear_{"clear_table", true};
};

TEST_F(SimScenarios, SidePickupLiftsTheUprightTeaBox) {
  // One side pickup of the upright box succeeds about three times in four (2026-12-17, 100 trials: 51 of the 70
  // without the obstacle), so the test allows up to three, each on the scene loaded afresh: it fails when side
  // grasping fails again and again, not at the measured miss rate.
  constexpr int kTries = 3;
  pick_executive::PickupResultConstPtr r;
  double z0 = 0;
  for (int k = 1; k <= kTries; ++k) {
    load("tea_box_side.yaml");
    z0 = groundTruth().poses.at(0).position.z;
    pick_executive::PickupGoal goal;
    goal.pregrasp = pick_executive::PickupGoal::SIDE;
    goal.use_global = true;
    goal.use_reactive = true;
    goal.lift_height = 0.1;
    ASSERT_TRUE(sendAndWait(pickup_, goal, 240)) << "no result within 240 s";
    r = pickup_.getResult();
    std::printf("  side pickup %d of at most %d:\n", k, kTries);
    printPhases(*r);
    if (r->success) break;
  }
  EXPECT_TRUE(r->success) << kTries << " side pickups failed, the last: " << r->error_message;
  const GetObjectPoses::Response truth = groundTruth();
  EXPECT_NEAR(truth.poses.at(0).position.z - z0, 0.1, 0.03) << "the tea box did not rise with the hand";
  EXPECT_EQ(truth.location.at(0), GetObjectPoses::Response::ELSEWHERE) << "in the hand, not on the table";
  // A side grasp: the chosen pose's Gx stays horizontal-ish (within 45 deg).
  const auto& q = r->chosen_grasp.pose.orientation;
  const double gx_z = 2.0 * (q.x * q.z - q.w * q.y);  // z component of the rotation's first column
  EXPECT_LT(std::abs(gx_z), std::sqrt(0.5)) << "not a side grasp";
}

TEST_F(SimScenarios, AimedSidePickupTakesTheTeaBoxNotTheCanBeforeIt) {
  // The paper's figure 7: a soup can stands before the tea box the side pregrasp is aimed at. With ANY_OBJECT the
  // searches took the can in 26 of 30 trials (2026-12-17); with AIMED_OBJECT the grasp must stay on the box. One
  // aimed pickup succeeds about 2 in 3 (20 of 30 on 2026-12-18: the others miss or meet the can on a straight move),
  // so up to four tries (scene loaded afresh): three all failed in 1 of 9 runs of this file (2026-12-18), about the
  // (1/3)^3 = 3.7 % expected; four fail in about 1.2 %. Taking the can fails at once.
  constexpr int kTries = 4;
  pick_executive::PickupResultConstPtr r;
  GetObjectPoses::Response before, after;
  for (int k = 1; k <= kTries; ++k) {
    load("tea_box_side_obstacle.yaml");
    before = groundTruth();
    pick_executive::PickupGoal goal;
    goal.pregrasp = pick_executive::PickupGoal::SIDE;
    goal.target = pick_executive::PickupGoal::AIMED_OBJECT;
    goal.use_global = true;
    goal.use_reactive = true;
    goal.lift_height = 0.1;
    ASSERT_TRUE(sendAndWait(pickup_, goal, 240)) << "no result within 240 s";
    r = pickup_.getResult();
    after = groundTruth();
    std::printf("  aimed side pickup %d of at most %d:\n", k, kTries);
    printPhases(*r);
    for (size_t i = 0; i < after.names.size(); ++i) {
      if (after.names[i] != "tea_box") {
        ASSERT_LT(after.poses[i].position.z - before.poses[i].position.z, 0.02) << after.names[i] << " was taken";
      }
    }
    if (r->success) break;
  }
  EXPECT_TRUE(r->success) << kTries << " aimed side pickups failed, the last: " << r->error_message;
  ASSERT_EQ(before.names.size(), after.names.size());
  for (size_t i = 0; i < after.names.size(); ++i) {
    const double rise = after.poses[i].position.z - before.poses[i].position.z;
    if (after.names[i] == "tea_box") {
      EXPECT_NEAR(rise, 0.1, 0.03) << "the tea box did not rise with the hand";
    } else {
      EXPECT_LT(rise, 0.02) << after.names[i] << " rose: the wrong object was taken";
      EXPECT_EQ(after.location[i], GetObjectPoses::Response::ON_TABLE) << after.names[i];
    }
  }
}

TEST_F(SimScenarios, PregraspLookingPastTheTableEndsAtTheFirstSearch) {
  // The can stays at the centre; the hand looks down 30 cm beyond the table's far edge (x = 1.2), where the floor is
  // out of the stereo range: the only points are the hand's own fingers, which grasp_adjust removes.
  load("soup_can.yaml");
  pick_executive::PickupGoal goal;
  goal.pregrasp = pick_executive::PickupGoal::GIVEN;
  goal.given_pregrasp.header.frame_id = "base_footprint";
  goal.given_pregrasp.pose.position.x = 1.5;
  goal.given_pregrasp.pose.position.y = 0.0;
  goal.given_pregrasp.pose.position.z = 0.75 + 0.18 + 0.186;  // fingertips 18 cm above the table, Gx down
  goal.given_pregrasp.pose.orientation.y = std::sqrt(0.5);
  goal.given_pregrasp.pose.orientation.w = std::sqrt(0.5);
  goal.use_global = true;
  goal.use_reactive = true;
  const ros::WallTime t0 = ros::WallTime::now();
  ASSERT_TRUE(sendAndWait(pickup_, goal, 120)) << "hang: no result within 120 s";
  const auto r = pickup_.getResult();
  printPhases(*r);
  std::printf("  nothing seen after %.1f s wall\n", (ros::WallTime::now() - t0).toSec());
  EXPECT_FALSE(r->success);
  // Known gap: a few hundred points survive grasp_adjust's filters in this view (mismatches at the hand's own
  // fingers, noise), so the search may still find "points" and report NO_VIABLE_GRASP instead of NOTHING_SEEN. Either
  // way it must end at the search, without a grasp (clear_table reads both as "nothing graspable").
  EXPECT_TRUE(r->error_code == pick_executive::PickupResult::NOTHING_SEEN ||
              r->error_code == pick_executive::PickupResult::NO_VIABLE_GRASP)
      << r->error_code << ": " << r->error_message;
  // It starts with the first search and never grasps. (The global search's grid re-centred on the nearest points
  // may take a phantom in this view for an object: then the hand moves there, looks again, and the local search finds
  // nothing; seen once in CI.)
  const std::vector<std::string> first{"MOVE_TO_PREGRASP", "SENSE", "GLOBAL_SEARCH"};
  ASSERT_GE(r->phase_names.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(r->phase_names.begin(), r->phase_names.begin() + 3), first);
  EXPECT_EQ(std::count(r->phase_names.begin(), r->phase_names.end(), "GRASP"), 0) << "no grasp may be attempted";
  EXPECT_EQ(groundTruth().location.at(0), GetObjectPoses::Response::ON_TABLE) << "the can was not touched";
}

/// Sends @p goal to clear_table and waits up to 600 s (wall); prints the outcome. Null on timeout (a failure).
pick_executive::ClearTableResultConstPtr clearAndWait(ClearClient& clear, const pick_executive::ClearTableGoal& goal,
                                                      int* feedback_attempts) {
  clear.sendGoal(goal, ClearClient::SimpleDoneCallback(), ClearClient::SimpleActiveCallback(),
                 [feedback_attempts](const pick_executive::ClearTableFeedbackConstPtr& fb) {
                   *feedback_attempts += fb->attempt_done ? 1 : 0;
                 });
  const ros::WallTime t0 = ros::WallTime::now();
  const ros::WallTime end = t0 + ros::WallDuration(600);
  while (ros::ok() && ros::WallTime::now() < end && !clear.getState().isDone()) ros::WallDuration(0.05).sleep();
  if (!clear.getState().isDone()) {
    ADD_FAILURE() << "clear_table did not finish within 600 s";
    return nullptr;
  }
  const auto r = clear.getResult();
  if (!r) return nullptr;
  std::printf("clear_table (pregrasp %u): %d (%s), %d dropped in %zu attempts, %.1f s simulated, %.1f s wall\n",
              goal.pregrasp, r->stop_code, r->stop_message.c_str(), r->objects_dropped, r->attempts.size(),
              r->total_time, (ros::WallTime::now() - t0).toSec());
  for (const auto& a : r->attempts) printPhases(a);
  return r;
}

TEST_F(SimScenarios, ClearTableDropsAllThreeObjectsIntoTheBin) {
  load("clutter_top_3.yaml");
  const GetObjectPoses::Response before = groundTruth();
  ASSERT_EQ(before.names.size(), 3u);
  pick_executive::ClearTableGoal goal;
  goal.pregrasp = pick_executive::PickupGoal::TOP;
  goal.use_global = true;
  goal.use_reactive = true;
  // As the experiment runs (--max-failures 4): the server's default of 2 ended a CI run after the tea bag box
  // slipped out twice on the way to the bin (drops over the bin are a few per cent of pickups, README); all three
  // must still end in the bin.
  goal.max_consecutive_failures = 4;
  int feedback_attempts = 0;
  const auto r = clearAndWait(clear_, goal, &feedback_attempts);
  ASSERT_TRUE(r);
  const GetObjectPoses::Response after = groundTruth();
  for (size_t i = 0; i < after.names.size(); ++i)
    EXPECT_EQ(after.location.at(i), GetObjectPoses::Response::IN_BIN) << after.names[i] << " not in the bin";
  EXPECT_EQ(r->stop_code, pick_executive::ClearTableResult::CLEARED) << r->stop_message;
  // objects_dropped counts what the executive let go of over the bin. An object that slips out on the way (the
  // verdict "over the bin" finds the fingers closed) may still fall into the bin when it slips near it: a CI run of
  // f7d9997 ended with all three in the bin and 2 dropped. So each object in the bin was either dropped there or lost
  // on the way, and no more than three drops may be claimed.
  const auto lost = std::count_if(r->attempts.begin(), r->attempts.end(), [](const pick_executive::PickupResult& a) {
    return a.error_code == pick_executive::PickupResult::DROPPED_AFTER_LIFT &&
           a.error_message.rfind("over the bin", 0) == 0;
  });
  EXPECT_LE(r->objects_dropped, 3);
  EXPECT_GE(r->objects_dropped + lost, 3)
      << r->objects_dropped << " dropped, " << lost << " lost on the way to the bin";
  EXPECT_EQ(feedback_attempts, static_cast<int>(r->attempts.size())) << "one attempt_done feedback per attempt";
}

void SimScenarios::clearSpreadTop2(uint8_t pregrasp) {
  load("spread_top_2.yaml");
  pick_executive::ClearTableGoal goal;
  goal.pregrasp = pregrasp;
  goal.use_global = true;
  goal.use_reactive = true;
  goal.max_consecutive_failures = 4;
  int feedback_attempts = 0;
  const auto r = clearAndWait(clear_, goal, &feedback_attempts);
  ASSERT_TRUE(r);
  const GetObjectPoses::Response after = groundTruth();
  for (size_t i = 0; i < after.names.size(); ++i)
    EXPECT_EQ(after.location.at(i), GetObjectPoses::Response::IN_BIN) << after.names[i] << " not in the bin";
  EXPECT_EQ(r->stop_code, pick_executive::ClearTableResult::CLEARED) << r->stop_message;
  EXPECT_NE(r->stop_message.find("0 objects on the table"), std::string::npos) << r->stop_message;
}

TEST_F(SimScenarios, ClearTableWithAutoPregraspsReachesObjectsBeyondTheFixedView) {
  // Two objects 20-25 cm from the workspace centre (beyond the fixed pregrasp's global search), one only 3.5 cm high:
  // AUTO aims a pregrasp at each object the head cloud shows, so both end in the bin.
  clearSpreadTop2(pick_executive::PickupGoal::AUTO);
}

TEST_F(SimScenarios, ClearTableFromTheFixedPregraspTurnsToTheHeadForObjectsBeyondItsView) {
  // The same two objects with the fixed TOP pregrasp: its search finds nothing graspable there, but the head still
  // sees both, so the clearing goes on with pregrasps aimed at them instead of calling the table clear (before
  // 2026-12-18 it stopped CLEARED after the first look, both objects on the table).
  clearSpreadTop2(pick_executive::PickupGoal::TOP);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_scenarios");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}

namespace {

/// Points filling the detergent bottle of figure2_detergent.yaml (objects/detergent_bottle.urdf: its two boxes, in
/// the link frame at the body's centre) every 3 mm, posed at @p world_from_object: the ground truth a grasp's boxes
/// must not enter.
std::vector<Eigen::Vector3f> bottleVolume(const Eigen::Isometry3f& world_from_object) {
  const struct {
    Eigen::Vector3f centre, size;
  } boxes[] = {{{0, 0, 0}, {0.05f, 0.08f, 0.12f}}, {{0.045f, 0, -0.015f}, {0.04f, 0.07f, 0.09f}}};
  std::vector<Eigen::Vector3f> points;
  for (const auto& b : boxes) {
    const Eigen::Vector3f lo = b.centre - b.size / 2;
    for (float x = 0; x <= b.size.x() + 1e-6f; x += 0.003f)
      for (float y = 0; y <= b.size.y() + 1e-6f; y += 0.003f)
        for (float z = 0; z <= b.size.z() + 1e-6f; z += 0.003f)
          points.push_back(world_from_object * (lo + Eigen::Vector3f(x, y, z)));
  }
  return points;
}

/// Points of @p volume inside the palm or a finger of grasp_adjust's hand model posed at @p grasp (world frame).
size_t collisions(const std::vector<Eigen::Vector3f>& volume, const geometry_msgs::Pose& grasp) {
  static const grasp_adjust::GripperModel model =
      grasp_adjust::GripperModel::fromYamlFile(ros::package::getPath("grasp_adjust") + "/config/gripper_model.yaml");
  Eigen::Isometry3d pose;
  tf2::fromMsg(grasp, pose);
  size_t n = 0;
  for (const auto id :
       {grasp_adjust::BoxId::kPalm, grasp_adjust::BoxId::kLeftFinger, grasp_adjust::BoxId::kRightFinger})
    n += model.pointsInBox(volume, pose.cast<float>(), id).size();
  return n;
}

std::string describe(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d pose;
  tf2::fromMsg(p, pose);
  const Eigen::Vector3d gy = pose.linear().col(1);
  char text[160];
  std::snprintf(text, sizeof text, "at (%.3f, %.3f, %.3f), fingers closing along (%.2f, %.2f, %.2f)", p.position.x,
                p.position.y, p.position.z, gy.x(), gy.y(), gy.z());
  return text;
}

}  // namespace

TEST_F(SimScenarios, MultiViewMapAvoidsTheCollisionOfTheHeadOnlyPlan) {
  load("figure2_detergent.yaml");
  const ros::Time loaded = ros::Time::now();
  const auto truth = groundTruth();
  ASSERT_EQ(truth.names.size(), 1u);
  Eigen::Isometry3d world_from_bottle;
  tf2::fromMsg(truth.poses[0], world_from_bottle);
  const std::vector<Eigen::Vector3f> volume = bottleVolume(world_from_bottle.cast<float>());

  // Head-only planning: the AUTO pregrasp from the head cloud (as the executive aims it) and grasp_adjust's global
  // search on the head cloud alone.
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  sensor_msgs::PointCloud2ConstPtr head;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60);
  while (ros::WallTime::now() < deadline && (!head || head->header.stamp <= loaded))
    head = ros::topic::waitForMessage<sensor_msgs::PointCloud2>("head_stereo/points2", ros::Duration(5));
  ASSERT_TRUE(head && head->header.stamp > loaded) << "no head cloud after the scene was loaded";
  sensor_msgs::PointCloud2 head_base;
  tf2::doTransform(
      *head, head_base,
      tf_buffer.lookupTransform("base_footprint", head->header.frame_id, head->header.stamp, ros::Duration(5)));
  pcl::PointCloud<pcl::PointXYZ> head_points;
  pcl::fromROSMsg(head_base, head_points);
  const pick_executive::Workspace ws;
  const auto clusters = pick_executive::segmentTabletop(head_points, ws, pick_executive::TabletopParams());
  ASSERT_EQ(clusters.size(), 1u) << "the head sees one object";
  std::printf("  head sees the bottle %.3f m deep (x) and %.3f m wide (y); truly 0.09 x 0.08 at the bottom\n",
              clusters[0].max.x() - clusters[0].min.x(), clusters[0].max.y() - clusters[0].min.y());
  EXPECT_LT(clusters[0].max.x(), world_from_bottle.translation().x() + 0.035) << "the head sees the protrusion";
  const Eigen::Isometry3d intended =
      pick_executive::backOff(pick_executive::pregraspAbove(clusters[0], ws, 0.1, 0.03), -0.1);

  actionlib::SimpleActionClient<grasp_adjust::AdjustGraspAction> adjust("adjust_grasp", true);
  ASSERT_TRUE(adjust.waitForServer(ros::Duration(30)));
  grasp_adjust::AdjustGraspGoal search;
  search.intended_pose.header.frame_id = "base_footprint";
  search.intended_pose.pose = tf2::toMsg(intended);
  search.mode = grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH;
  search.cloud = *head;
  search.has_table = true;
  search.table_height = ws.table_height;
  search.max_results = 1;
  // As the executive plans on a box (its outline fills at least ~auto_squeeze_fill, 0.86, of its rectangle): the
  // search keeps the fingers' closing direction within 30 deg of the pregrasp's, across the body's narrow side.
  // Unbounded, a pregrasp 3 deg off the body's axis sent the global search to a grasp across its 8 cm width.
  EXPECT_GE(clusters[0].fill, 0.86) << "the head sees the bottle's body as a box";
  const auto window = pick_executive::squeezeYawWindow(intended, intended.linear().col(1), M_PI / 6);
  search.limit_yaw = true;
  search.min_yaw = window.first;
  search.max_yaw = window.second;
  ASSERT_TRUE(sendAndWait(adjust, search, 60));
  const auto planned = adjust.getResult();
  ASSERT_EQ(planned->error_code, 0) << planned->error_message;
  ASSERT_FALSE(planned->grasps.empty());
  const geometry_msgs::Pose head_grasp = planned->grasps[0].pose.pose;
  const size_t head_hits = collisions(volume, head_grasp);
  std::printf("  head-only plan: %s, %u points in the hand by its own view, %zu of the true bottle's %zu\n",
              describe(head_grasp).c_str(), planned->grasps[0].features.collision_points, head_hits, volume.size());
  EXPECT_GT(head_hits, 20u) << "the head-only plan was expected to put a finger into the hidden protrusion";

  // The executive with three gripper views and the head cloud fused: both searches plan on the map.
  pick_executive::PickupGoal goal;
  goal.pregrasp = pick_executive::PickupGoal::AUTO;
  goal.use_global = true;
  goal.use_reactive = true;
  goal.views = 3;
  goal.lift_height = 0.1;
  ASSERT_TRUE(sendAndWait(pickup_, goal, 500)) << "pickup did not finish";
  const auto r = pickup_.getResult();
  printPhases(*r);
  // The first pass's grasp: a regrasp plans on the bottle where the missed grasp left it, not where it stood.
  ASSERT_FALSE(r->attempted_grasps.empty()) << r->error_message;
  const geometry_msgs::Pose& fused_grasp = r->attempted_grasps.front().pose;
  const size_t fused_hits = collisions(volume, fused_grasp);
  std::printf("  multi-view plan: %s, %zu points of the true bottle in the hand (%zu grasp(s) tried)\n",
              describe(fused_grasp).c_str(), fused_hits, r->attempted_grasps.size());
  EXPECT_EQ(fused_hits, 0u) << "planned on the fused map, the grasp still enters the bottle";
  // Whether the lift holds is the reactive grasp's matter, not the map's: the collision-free grasp on the 0.6 kg
  // bottle's top 3 cm held in two of three runs (the pads slipped in the other), so it is reported, not required.
  std::printf("  multi-view pickup: %s\n", r->success ? "held after the lift" : r->error_message.c_str());
}
