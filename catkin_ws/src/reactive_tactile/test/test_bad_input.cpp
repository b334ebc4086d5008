// The reactive_grasp nodelet's handling of bad input (rostest: test/reactive_grasp_bad_input.test). This node fakes
// the robot: move_gripper and gripper_command servers that move an ideal hand at once (published on tf and
// joint_states), and a pressure stream whose faults each test scripts. Wall time throughout.
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <reactive_tactile/AdjustGraspContacts.h>
#include <reactive_tactile/CompliantClose.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <reactive_tactile/PressureState.h>
#include <reactive_tactile/ReactiveGraspAction.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <string>

namespace {

using reactive_tactile::GripperCommandAction;
using reactive_tactile::MoveGripperAction;
using reactive_tactile::MoveGripperResult;
using reactive_tactile::ReactiveGraspAction;
using reactive_tactile::ReactiveGraspGoal;
using reactive_tactile::ReactiveGraspResult;

enum class Stream { kGood, kSilent, kWrongCount, kAllZero, kBackwards, kStopAfter };

/// The fake robot: an ideal hand and a scripted pressure stream.
class FakeRobot {
 public:
  FakeRobot()
      : move_server_(
            nh_, "move_gripper", [this](const auto& g) { onMove(g); }, false),
        gripper_server_(
            nh_, "gripper_command", [this](const auto& g) { onGripper(g); }, false) {
    pressure_pub_ = nh_.advertise<reactive_tactile::PressureState>("pressure", 10);
    joints_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    move_server_.start();
    gripper_server_.start();
    timer_ = nh_.createWallTimer(ros::WallDuration(0.02), &FakeRobot::tick, this);  // 50 Hz pressure, tf, joints
  }

  void reset(Stream stream, int stop_after = 0, bool fail_moves = false) {
    std::lock_guard<std::mutex> lock(mutex_);
    stream_ = stream;
    stop_after_ = stop_after;
    sent_ = 0;
    fail_moves_ = fail_moves;
    max_effort_ = 0;
    max_move_force_ = 0;
    gripper_goals_ = move_goals_ = 0;
    bad_effort_ = false;
  }
  double maxEffort() const { return max_effort_; }
  double maxMoveForce() const { return max_move_force_; }
  int gripperGoals() const { return gripper_goals_; }
  int moveGoals() const { return move_goals_; }
  bool badEffort() const { return bad_effort_; }

 private:
  void onMove(const reactive_tactile::MoveGripperGoalConstPtr& goal) {
    MoveGripperResult result;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++move_goals_;
      max_move_force_ = std::max(max_move_force_.load(), goal->max_contact_force);
      if (!(goal->max_contact_force > 0)) bad_effort_ = true;
      if (fail_moves_) {
        result.outcome = MoveGripperResult::FAILED;
        result.message = "fake arm: joint limits";
      } else {
        pose_ = goal->target_pose.pose;
        result.outcome = MoveGripperResult::REACHED;
      }
      result.final_pose.header.frame_id = "world";
      result.final_pose.header.stamp = ros::Time::now();
      result.final_pose.pose = pose_;
    }
    if (result.outcome == MoveGripperResult::FAILED) {
      move_server_.setAborted(result, result.message);
    } else {
      move_server_.setSucceeded(result);
    }
  }

  void onGripper(const reactive_tactile::GripperCommandGoalConstPtr& goal) {
    reactive_tactile::GripperCommandResult result;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++gripper_goals_;
      max_effort_ = std::max(max_effort_.load(), goal->max_effort);
      if (!(goal->max_effort > 0)) bad_effort_ = true;  // <= 0 would mean unlimited
      gap_ = std::clamp(goal->position, 0.0, 0.09);
      result.position = gap_;
      result.reached_goal = true;
    }
    gripper_server_.setSucceeded(result);
  }

  void tick(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    geometry_msgs::TransformStamped t;
    t.header.stamp = now;
    t.header.frame_id = "world";
    t.child_frame_id = "r_gripper_palm_link";
    t.transform.translation.x = pose_.position.x;
    t.transform.translation.y = pose_.position.y;
    t.transform.translation.z = pose_.position.z;
    t.transform.rotation = pose_.orientation;
    tf_.sendTransform(t);
    sensor_msgs::JointStatePtr joints(new sensor_msgs::JointState);
    joints->header.stamp = now;
    joints->name = {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"};
    joints->position = {gap_ / 2, gap_ / 2};
    joints_pub_.publish(joints);

    if (stream_ == Stream::kSilent || (stream_ == Stream::kStopAfter && sent_ >= stop_after_)) return;
    reactive_tactile::PressureStatePtr msg(new reactive_tactile::PressureState);
    msg->header.stamp = now;
    const size_t cells = stream_ == Stream::kWrongCount ? 21 : 22;
    std::uniform_int_distribution<int> noise(-4, 4);
    for (size_t i = 0; i < cells; ++i) {
      msg->l_finger_tip.push_back(static_cast<int16_t>(stream_ == Stream::kAllZero ? 0 : 2000 + noise(rng_)));
      msg->r_finger_tip.push_back(static_cast<int16_t>(stream_ == Stream::kAllZero ? 0 : 2500 + noise(rng_)));
    }
    // Backwards: every 30th sample carries a stamp a second old (e.g. two drivers on one topic).
    if (stream_ == Stream::kBackwards && sent_ % 30 == 29) msg->header.stamp = now - ros::Duration(1.0);
    ++sent_;
    pressure_pub_.publish(msg);
  }

  ros::NodeHandle nh_;
  actionlib::SimpleActionServer<MoveGripperAction> move_server_;
  actionlib::SimpleActionServer<GripperCommandAction> gripper_server_;
  ros::Publisher pressure_pub_, joints_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::WallTimer timer_;
  std::mutex mutex_;
  std::mt19937 rng_{7};
  Stream stream_ = Stream::kSilent;
  int stop_after_ = 0, sent_ = 0;
  bool fail_moves_ = false;
  geometry_msgs::Pose pose_ = [] {
    geometry_msgs::Pose p;
    p.position.x = 0.6;
    p.position.z = 1.1;
    p.orientation.y = std::sin(M_PI / 4);
    p.orientation.w = std::cos(M_PI / 4);
    return p;
  }();
  double gap_ = 0.09;
  std::atomic<double> max_effort_{0}, max_move_force_{0};
  std::atomic<int> gripper_goals_{0}, move_goals_{0};
  std::atomic<bool> bad_effort_{false};
};

FakeRobot* robot = nullptr;

/// A top grasp 10 cm below the hand's start, opening 3 cm, 7 N.
ReactiveGraspGoal topGoal() {
  ReactiveGraspGoal g;
  g.final_grasp_pose.header.frame_id = "world";
  g.final_grasp_pose.pose.position.x = 0.6;
  g.final_grasp_pose.pose.position.z = 1.0;
  g.final_grasp_pose.pose.orientation.y = std::sin(M_PI / 4);
  g.final_grasp_pose.pose.orientation.w = std::cos(M_PI / 4);
  g.approach_distance = 0.05;
  g.gripper_opening = 0.03;
  g.max_contact_force = 7.0;
  return g;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(client_.waitForServer(ros::Duration(30))) << "no reactive_grasp server"; }

  /// Sends @p goal and waits (bounded) for the result.
  ReactiveGraspResult grasp(const ReactiveGraspGoal& goal, actionlib::SimpleClientGoalState* state,
                            double timeout = 40.0) {
    client_.sendGoal(goal);
    EXPECT_TRUE(client_.waitForResult(ros::Duration(timeout))) << "no result within " << timeout << " s";
    *state = client_.getState();
    return client_.getResult() ? *client_.getResult() : ReactiveGraspResult();
  }

  actionlib::SimpleActionClient<ReactiveGraspAction> client_{"reactive_grasp", true};
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST_F(BadInput, NoPressureDataAbortsBeforeMoving) {
  robot->reset(Stream::kSilent);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::NO_PRESSURE_DATA) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "no pressure data")) << r.error_message;
  EXPECT_EQ(robot->moveGoals(), 0) << "the hand must not move without pressure data";
}

TEST_F(BadInput, WrongCellCount) {
  robot->reset(Stream::kWrongCount);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::BAD_PRESSURE_DATA) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "expected 22 cells per fingertip, got 21")) << r.error_message;
  EXPECT_EQ(robot->moveGoals(), 0);
}

TEST_F(BadInput, AllZeroFingertips) {
  robot->reset(Stream::kAllZero);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::BAD_PRESSURE_DATA) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "all fingertip cells read zero")) << r.error_message;
}

TEST_F(BadInput, NonMonotonicStamps) {
  robot->reset(Stream::kBackwards);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::BAD_PRESSURE_DATA) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "non-monotonic stamps")) << r.error_message;
}

TEST_F(BadInput, SensorStopsMidGrasp) {
  // 60 samples (1.2 s): past the pregrasp, into the zeroing after the open (50 samples 0.05 s apart take 2.5 s).
  robot->reset(Stream::kStopAfter, 60);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::STALE_PRESSURE_DATA) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "pressure data stopped")) << r.error_message;
  EXPECT_GT(robot->moveGoals(), 0) << "the stream died mid-grasp, after the hand had moved";
}

TEST_F(BadInput, MotionFailure) {
  robot->reset(Stream::kGood, 0, true);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::MOTION_FAILED) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "fake arm: joint limits")) << r.error_message;
}

TEST_F(BadInput, EmptyGraspIsLostAndNeverExceedsTheForceLimit) {
  // Nothing to grasp: the fingers close on air. The result must say so, and no command may exceed 7 N.
  robot->reset(Stream::kGood);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  const ReactiveGraspResult r = grasp(topGoal(), &state, 60.0);
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::OBJECT_LOST) << r.error_message;
  EXPECT_NEAR(r.gripper_opening, 0.0, 1e-6);
  EXPECT_TRUE(r.l_touching_cells.empty() && r.r_touching_cells.empty());
  EXPECT_EQ(r.final_pose.header.frame_id, "world");
  EXPECT_GT(robot->gripperGoals(), 10);
  EXPECT_GT(robot->maxEffort(), 0.0);
  EXPECT_LE(robot->maxEffort(), 7.0 + 1e-9);
  EXPECT_LE(robot->maxMoveForce(), 7.0 + 1e-9);
  EXPECT_FALSE(robot->badEffort()) << "a command without a force limit was sent";
}

TEST_F(BadInput, InvalidGoals) {
  robot->reset(Stream::kGood);
  actionlib::SimpleClientGoalState state(actionlib::SimpleClientGoalState::PENDING);
  ReactiveGraspGoal g = topGoal();
  g.final_grasp_pose.pose.position.x = std::numeric_limits<double>::quiet_NaN();
  ReactiveGraspResult r = grasp(g, &state);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::INVALID_GOAL) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "not finite")) << r.error_message;

  g = topGoal();
  g.final_grasp_pose.pose.orientation.w *= 1.5;
  r = grasp(g, &state);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::INVALID_GOAL) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "unit quaternion")) << r.error_message;

  g = topGoal();
  g.max_contact_force = 0;
  r = grasp(g, &state);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::INVALID_GOAL) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "max_contact_force")) << r.error_message;

  g = topGoal();
  g.final_grasp_pose.header.frame_id = "no_such_frame";
  r = grasp(g, &state);
  EXPECT_EQ(r.error_code, ReactiveGraspResult::INVALID_GOAL) << r.error_message;
  EXPECT_TRUE(contains(r.error_message, "no_such_frame")) << r.error_message;
  EXPECT_EQ(state, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(robot->moveGoals(), 0) << "invalid goals must not move the hand";
}

TEST_F(BadInput, NearlyUnitQuaternionIsNormalisedAndPreemptWorks) {
  robot->reset(Stream::kGood);
  ReactiveGraspGoal g = topGoal();
  g.final_grasp_pose.pose.orientation.w *= 1.002;  // close to unit: accepted with a warning
  g.approach_distance = 0;                         // default 0.1 m
  client_.sendGoal(g);
  // Let it get going (past the pregrasp), then cancel.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20);
  while (robot->moveGoals() < 2 && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
  ASSERT_GE(robot->moveGoals(), 1) << "the nearly-unit goal was not run";
  client_.cancelGoal();
  ASSERT_TRUE(client_.waitForResult(ros::Duration(20)));
  EXPECT_EQ(client_.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  ASSERT_TRUE(client_.getResult());
  EXPECT_EQ(client_.getResult()->error_code, ReactiveGraspResult::PREEMPTED) << client_.getResult()->error_message;
}

TEST_F(BadInput, ServicesReportTheTruth) {
  robot->reset(Stream::kGood);
  reactive_tactile::CompliantClose close;
  close.request.max_contact_force = 5.0;
  ASSERT_TRUE(ros::service::waitForService("compliant_close", ros::Duration(10)));
  ASSERT_TRUE(ros::service::call("compliant_close", close));
  EXPECT_FALSE(close.response.success) << "nothing between the fingers";
  EXPECT_TRUE(contains(close.response.message, "OBJECT_LOST")) << close.response.message;
  EXPECT_LE(robot->maxEffort(), 5.0 + 1e-9);

  reactive_tactile::AdjustGraspContacts adjust;
  adjust.request.max_contact_force = -1;
  ASSERT_TRUE(ros::service::call("adjust_grasp_contacts", adjust));
  EXPECT_FALSE(adjust.response.success);
  EXPECT_TRUE(contains(adjust.response.message, "INVALID_GOAL")) << adjust.response.message;

  robot->reset(Stream::kSilent);
  close.request.max_contact_force = 5.0;
  ASSERT_TRUE(ros::service::call("compliant_close", close));
  EXPECT_FALSE(close.response.success);
  EXPECT_TRUE(contains(close.response.message, "NO_PRESSURE_DATA") ||
              contains(close.response.message, "STALE_PRESSURE_DATA"))
      << close.response.message;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_reactive_grasp_bad_input");
  ros::AsyncSpinner spinner(4);  // the fake servers' callbacks, the timer, the clients
  spinner.start();
  FakeRobot fake;
  robot = &fake;
  const int ret = RUN_ALL_TESTS();
  robot = nullptr;
  return ret;
}
