// The pick executive on the whole simulated stack (rostest: test/sim_pickup.test): an invalid goal is refused
// without moving the hand, then one TOP pickup of the soup can with global search and the reactive grasp succeeds
// (the executive's own re-plan and regrasp allowed), and the simulator's ground truth (used here only, never
// by the executive) shows the can lifted by ~lift_height.
#include <actionlib/client/simple_action_client.h>
#include <grasp_adjust/gripper_model.h>
#include <gtest/gtest.h>
#include <pick_executive/PickupAction.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <ros/ros.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

namespace {

using PickupClient = actionlib::SimpleActionClient<pick_executive::PickupAction>;

bool objectPose(const std::string& name, geometry_msgs::Pose* out) {
  pr2_sim_bullet::GetObjectPoses srv;
  if (!ros::service::call("get_object_poses", srv)) return false;
  for (size_t i = 0; i < srv.response.names.size(); ++i) {
    if (srv.response.names[i] == name) {
      *out = srv.response.poses[i];
      return true;
    }
  }
  return false;
}

class SimPickup : public ::testing::Test {
 protected:
  void SetUp() override {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60);
    while (!client_.isServerConnected() && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
    ASSERT_TRUE(client_.isServerConnected()) << "no pickup server";
    ASSERT_TRUE(ros::service::waitForService("get_object_poses", ros::Duration(60)));
    // Goals stamped 0 (no /clock yet) would be dropped by the server as older than its last goal.
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30);
    while (ros::Time::now().isZero() && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
    ASSERT_FALSE(ros::Time::now().isZero()) << "no /clock";
  }

  /// Sends @p goal and waits at most @p wall_timeout wall seconds (the sim clock may run at any rate).
  /// On a timeout it prints the last phase the feedback named and the simulated time spent: a pickup still busy
  /// (a reactive grasp with many adjustments took 79 s of the 83 s of one on 2026-12-18) reads differently there from
  /// a stalled one.
  /// @p on_phase, if given, is called (on a spinner thread) with each phase the feedback newly names.
  bool send(const pick_executive::PickupGoal& goal, double wall_timeout,
            std::function<void(const std::string&)> on_phase = nullptr) {
    struct Progress {
      std::mutex mutex;
      std::string phase = "none";
      int feedbacks = 0;
    };
    auto progress = std::make_shared<Progress>();  // the spinner's threads write it
    client_.sendGoal(goal, PickupClient::SimpleDoneCallback(), PickupClient::SimpleActiveCallback(),
                     [progress, on_phase](const pick_executive::PickupFeedbackConstPtr& fb) {
                       bool changed;
                       {
                         std::lock_guard<std::mutex> lock(progress->mutex);
                         changed = progress->phase != fb->phase_name;
                         progress->phase = fb->phase_name;
                         ++progress->feedbacks;
                       }
                       if (changed && on_phase) on_phase(fb->phase_name);
                     });
    const ros::Time sim_start = ros::Time::now();
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      if (client_.getState().isDone()) return client_.getResult() != nullptr;
      ros::WallDuration(0.01).sleep();
    }
    {
      std::lock_guard<std::mutex> lock(progress->mutex);
      std::printf("no result within %.0f s wall: state %s, %d feedback(s), the last in phase %s, %.1f s simulated\n",
                  wall_timeout, client_.getState().toString().c_str(), progress->feedbacks, progress->phase.c_str(),
                  (ros::Time::now() - sim_start).toSec());
    }
    client_.cancelGoal();
    return false;
  }

  PickupClient client_{"pickup", true};
};

TEST_F(SimPickup, InvalidGoalsAreRefusedWithoutMoving) {
  geometry_msgs::Pose before, after;
  ASSERT_TRUE(objectPose("soup_can", &before));
  pick_executive::PickupGoal goal;
  goal.pregrasp = 7;
  ASSERT_TRUE(send(goal, 30));
  EXPECT_FALSE(client_.getResult()->success);
  EXPECT_EQ(client_.getResult()->error_code, pick_executive::PickupResult::INVALID_GOAL);
  EXPECT_TRUE(client_.getResult()->phase_names.empty()) << "an invalid goal must not start any phase";
  goal.pregrasp = pick_executive::PickupGoal::GIVEN;
  goal.given_pregrasp.header.frame_id = "world";
  goal.given_pregrasp.pose.orientation.w = 1.3;
  ASSERT_TRUE(send(goal, 30));
  EXPECT_EQ(client_.getResult()->error_code, pick_executive::PickupResult::INVALID_GOAL);
  goal.pregrasp = pick_executive::PickupGoal::TOP;
  goal.lift_height = -0.05;
  ASSERT_TRUE(send(goal, 30));
  EXPECT_EQ(client_.getResult()->error_code, pick_executive::PickupResult::INVALID_GOAL);
  ASSERT_TRUE(objectPose("soup_can", &after));
  EXPECT_NEAR(after.position.z, before.position.z, 1e-3);
}

TEST_F(SimPickup, TopPickupWithGlobalSearchAndReactiveGraspLiftsTheCan) {
  ros::NodeHandle pnh("~");
  double lift = 0.1;
  pnh.param("lift_height", lift, lift);
  geometry_msgs::Pose start, end;
  pick_executive::PickupGoal goal;
  goal.pregrasp = pick_executive::PickupGoal::TOP;
  goal.use_global = true;
  goal.use_reactive = true;
  goal.lift_height = lift;
  // One goal. The simulated grasp of a centred can misses about once in 5-10 tries (closes on nothing, or the can
  // slips out on the lift); the executive then looks and grasps once more itself (~regrasps 1), which is checked
  // below from the phases.
  ASSERT_TRUE(objectPose("soup_can", &start));
  const ros::WallTime t0 = ros::WallTime::now();
  const ros::Time s0 = ros::Time::now();
  // Where the can stands as each GRASP phase begins: a missed grasp may push it, and a regrasp then (rightly) aims at
  // where it went.
  std::mutex grasp_mutex;
  std::vector<geometry_msgs::Pose> can_at_grasp;
  const auto on_phase = [&](const std::string& phase) {
    geometry_msgs::Pose p;
    if (phase != "GRASP" || !objectPose("soup_can", &p)) return;
    std::lock_guard<std::mutex> lock(grasp_mutex);
    can_at_grasp.push_back(p);
  };
  ASSERT_TRUE(send(goal, 300, on_phase)) << "no result within 300 s";
  const double wall = (ros::WallTime::now() - t0).toSec();
  const double sim = (ros::Time::now() - s0).toSec();
  const pick_executive::PickupResultConstPtr r = client_.getResult();
  ASSERT_TRUE(objectPose("soup_can", &end));
  const double rise = end.position.z - start.position.z;
  std::printf("pickup: %s (%d: %s), %.1f s wall, %.1f s simulated, can rose %.4f m (lift %.3f m)\n",
              r->success ? "success" : "failure", r->error_code, r->error_message.c_str(), wall, sim, rise, lift);
  const geometry_msgs::Pose& g = r->chosen_grasp.pose;
  std::printf("  grasp at (%+.4f, %+.4f, %+.4f) from the can, orientation (%.3f, %.3f, %.3f, %.3f)\n",
              g.position.x - start.position.x, g.position.y - start.position.y, g.position.z - start.position.z,
              g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w);
  for (size_t i = 0; i < r->phase_names.size() && i < r->phase_times.size(); ++i)
    std::printf("  %-22s %.2f s\n", r->phase_names[i].c_str(), r->phase_times[i]);
  EXPECT_TRUE(r->success) << r->error_message;
  EXPECT_EQ(r->error_code, pick_executive::PickupResult::SUCCESS) << r->error_message;
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_NEAR(rise, lift, 0.2 * lift) << "ground truth: the can did not rise with the hand";
  // Every phase of the global pipeline in order (SENSE twice), each timed. Allowed extras, each at most once: the
  // executive's re-plan when the closer look's LOCAL_SEARCH finds nothing (GLOBAL_SEARCH, move, look, LOCAL_SEARCH
  // again), and its regrasp after a miss (the whole pipeline once more, the missed pass ending at GRASP or VERDICT).
  std::string phases;
  for (const std::string& name : r->phase_names) phases += name + " ";
  const std::string pass = "MOVE_TO_PREGRASP SENSE (GLOBAL_SEARCH MOVE_TO_NEW_PREGRASP SENSE LOCAL_SEARCH ){1,2}GRASP ";
  EXPECT_TRUE(std::regex_match(phases, std::regex("(" + pass + "(LIFT VERDICT )?)?" + pass + "LIFT VERDICT ")))
      << phases;
  const std::string plain =
      "MOVE_TO_PREGRASP SENSE GLOBAL_SEARCH MOVE_TO_NEW_PREGRASP SENSE LOCAL_SEARCH GRASP LIFT VERDICT ";
  if (phases != plain) std::printf("  (re-plan or regrasp: %s)\n", phases.c_str());
  ASSERT_EQ(r->phase_times.size(), r->phase_names.size());
  for (double t : r->phase_times) EXPECT_GE(t, 0.0);
  EXPECT_EQ(r->chosen_grasp.header.frame_id, "base_footprint");
  // One grasp per pass that reached GRASP; the last is the chosen one.
  const size_t passes = std::count(r->phase_names.begin(), r->phase_names.end(), std::string("GRASP"));
  ASSERT_EQ(r->attempted_grasps.size(), passes);
  EXPECT_EQ(r->attempted_grasps.back().pose.position.x, r->chosen_grasp.pose.position.x);
  // The chosen grasp's pivot (the target box centre, ahead of G's origin along the approach) is over the can as it
  // stood when that grasp began, within its radius (3.25 cm). Against the can's start, a regrasp after a miss that
  // pushed the can fails (0.0385 m in a CI run of d4afcdb).
  const grasp_adjust::GripperModel model;
  const grasp_adjust::Box& target = model.box(grasp_adjust::BoxId::kTarget);
  const Eigen::Vector3d pivot_g = (0.5 * (target.min + target.max)).cast<double>();
  const Eigen::Quaterniond q(g.orientation.w, g.orientation.x, g.orientation.y, g.orientation.z);
  const Eigen::Vector3d pivot = Eigen::Vector3d(g.position.x, g.position.y, g.position.z) + q.normalized() * pivot_g;
  std::lock_guard<std::mutex> lock(grasp_mutex);
  ASSERT_EQ(can_at_grasp.size(), passes) << "the can's pose at the start of each GRASP phase";
  const geometry_msgs::Point& can = can_at_grasp.back().position;
  std::printf("  pivot at (%+.4f, %+.4f) from the can's axis as the grasp began (the can %.4f m from its start)\n",
              pivot.x() - can.x, pivot.y() - can.y, std::hypot(can.x - start.position.x, can.y - start.position.y));
  EXPECT_LT(std::hypot(pivot.x() - can.x, pivot.y() - can.y), 0.0325);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_pickup");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
