// Seeded trials of reactive_tactile's reactive grasp in the simulator against the same grasp without the reactive
// behaviour (rostest: test/reactive_grasp_trials.test). Each trial plans a top grasp at the object's nominal
// position plus a lateral error of 1-2 cm along the closing direction (random sign, seeded) with the opening a
// planner would pick (the object's width plus 1.5 cm), grasps, lifts 10 cm, and checks with the ground truth that
// the object rose with the hand and stayed upright. The baseline is the plain grasp of grasp_demo: guarded descent
// to the same pose, close with the same force limit, lift.
//
// Private parameters: ~trials (per object and method), ~seed, ~min_reactive_rate.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <pr2_sim_bullet/LoadScene.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <reactive_tactile/ReactiveGraspAction.h>
#include <ros/ros.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

namespace {

using MoveClient = actionlib::SimpleActionClient<reactive_tactile::MoveGripperAction>;
using GripperClient = actionlib::SimpleActionClient<reactive_tactile::GripperCommandAction>;
using GraspClient = actionlib::SimpleActionClient<reactive_tactile::ReactiveGraspAction>;

constexpr double kTable = 0.75;
constexpr double kTipAhead = 0.186;     // m from the palm origin (G) to the fingertips along Gx
constexpr double kGraspHeight = 0.025;  // m, fingertips above the table at the planned grasp
constexpr double kLift = 0.10;
constexpr double kMaxForce = 20.0;  // N, the goal's force limit, also the baseline's squeeze
constexpr double kMaxTilt = 20.0 * M_PI / 180.0;

struct ObjectSpec {
  const char* scene;
  const char* name;
  double width;  ///< m along the closing direction (world y)
};

/// Top-grasp pose of G (x down, fingers closing along world y) with the fingertips at @p tips_z.
geometry_msgs::PoseStamped topPose(double x, double y, double tips_z) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "world";
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.position.z = tips_z + kTipAhead;
  p.pose.orientation.y = std::sin(M_PI / 4);
  p.pose.orientation.w = std::cos(M_PI / 4);
  return p;
}

/// Polls until the client's goal is done, at most @p wall_timeout wall seconds (the sim clock may run at any rate).
template <class Client>
bool waitDone(Client& client, double wall_timeout) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (client.getState().isDone()) return true;
    ros::WallDuration(0.002).sleep();
  }
  return false;
}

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

double tilt(const geometry_msgs::Pose& p) {
  const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  return std::acos(std::clamp(q.normalized().toRotationMatrix().col(2).z(), -1.0, 1.0));
}

class Trials : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle pnh("~");
    pnh.param("trials", trials_, 6);
    pnh.param("seed", seed_, 1);
    pnh.param("min_reactive_rate", min_reactive_rate_, 0.8);
  }

  void SetUp() override {
    // Wall-bounded: waitForServer's timeout is simulated time, which stops with the simulator.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60);
    while (!(move_.isServerConnected() && gripper_.isServerConnected() && grasp_.isServerConnected()) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_TRUE(move_.isServerConnected()) << "no move_gripper server";
    ASSERT_TRUE(gripper_.isServerConnected()) << "no gripper_command server";
    ASSERT_TRUE(grasp_.isServerConnected()) << "no reactive_grasp server";
    ASSERT_TRUE(ros::service::waitForService("load_scene", ros::Duration(60)));
    ASSERT_TRUE(ros::service::waitForService("get_object_poses", ros::Duration(60)));
    // Goals stamped 0 (no /clock yet) would be dropped by the servers as older than their last goal.
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30);
    while (ros::Time::now().isZero() && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
    ASSERT_FALSE(ros::Time::now().isZero()) << "no /clock";
  }

  bool load(const ObjectSpec& obj, geometry_msgs::Pose* start) {
    pr2_sim_bullet::LoadScene srv;
    srv.request.path = obj.scene;
    if (!ros::service::call("load_scene", srv) || !srv.response.success) {
      ADD_FAILURE() << "load_scene " << obj.scene << ": " << srv.response.message;
      return false;
    }
    return objectPose(obj.name, start);
  }

  bool move(const geometry_msgs::PoseStamped& target, double speed, bool guarded,
            reactive_tactile::MoveGripperResult* result = nullptr) {
    reactive_tactile::MoveGripperGoal goal;
    goal.target_pose = target;
    goal.target_pose.header.stamp = ros::Time::now();
    goal.speed = speed;
    goal.stop_on_contact = guarded;
    goal.max_contact_force = guarded ? 0.0 : kMaxForce;  // guarded: the backend's stop force (grasp_demo)
    move_.sendGoal(goal);
    if (!waitDone(move_, 60)) {
      move_.cancelGoal();
      ADD_FAILURE() << "move_gripper: no result within 60 s";
      return false;
    }
    if (result && move_.getResult()) *result = *move_.getResult();
    return true;
  }

  bool closeGripper(double gap, double effort) {
    reactive_tactile::GripperCommandGoal goal;
    goal.position = gap;
    goal.max_effort = effort;
    gripper_.sendGoal(goal);
    if (!waitDone(gripper_, 30)) {
      gripper_.cancelGoal();
      ADD_FAILURE() << "gripper_command: no result within 30 s";
      return false;
    }
    return true;
  }

  /// Lift from @p hand (G pose now), then check rise and tilt.
  bool lift(const ObjectSpec& obj, const geometry_msgs::Pose& start, const geometry_msgs::PoseStamped& hand,
            std::string* why) {
    geometry_msgs::PoseStamped up = hand;
    up.pose.position.z += kLift;
    reactive_tactile::MoveGripperResult r;
    if (!move(up, 0.1, false, &r)) return false;
    ros::WallDuration(0.05).sleep();
    geometry_msgs::Pose end;
    if (!objectPose(obj.name, &end)) {
      *why = "no ground truth";
      return false;
    }
    const double rise = end.position.z - start.position.z, t = tilt(end);
    std::ostringstream s;
    s.precision(3);
    s << "rise " << rise << " m, tilt " << t * 180 / M_PI << " deg (lift " << static_cast<int>(r.outcome) << " "
      << r.message << ", from palm z " << hand.pose.position.z << ")";
    *why = s.str();
    return rise > 0.8 * kLift && rise < 1.2 * kLift && t < kMaxTilt;
  }

  /// Lateral error of trial @p k: 1-2 cm along the closing direction, random sign, and up to 5 mm along Gz.
  Eigen::Vector2d offset(const ObjectSpec& obj, int k) const {
    std::mt19937 rng(static_cast<uint32_t>(seed_ * 100003 + k * 7919 + obj.width * 1e4));
    std::uniform_real_distribution<double> mag(0.01, 0.02), along(-0.005, 0.005);
    std::bernoulli_distribution sign(0.5);
    const double dy = (sign(rng) ? 1 : -1) * mag(rng);
    return Eigen::Vector2d(along(rng), dy);
  }

  bool reactiveTrial(const ObjectSpec& obj, int k, std::string* why) {
    geometry_msgs::Pose start;
    if (!load(obj, &start)) return false;
    const Eigen::Vector2d e = offset(obj, k);
    reactive_tactile::ReactiveGraspGoal goal;
    goal.final_grasp_pose = topPose(start.position.x + e.x(), start.position.y + e.y(), kTable + kGraspHeight);
    goal.final_grasp_pose.header.stamp = ros::Time::now();
    goal.approach_distance = 0.12;
    goal.gripper_opening = obj.width + 0.015;
    goal.max_contact_force = kMaxForce;
    grasp_.sendGoal(goal);
    if (!waitDone(grasp_, 120)) {
      grasp_.cancelGoal();
      *why = "reactive_grasp: no result within 120 s";
      return false;
    }
    const auto result = grasp_.getResult();
    std::string verdict = std::string(result->success ? "success" : "failure") + " (" + result->error_message + ")";
    geometry_msgs::PoseStamped hand = result->final_pose;
    if (!result->success) {
      *why = "reactive_grasp reported " + verdict;
      return false;
    }
    const bool ok = lift(obj, start, hand, why);
    *why += "; grasp " + verdict;
    return ok;
  }

  bool baselineTrial(const ObjectSpec& obj, int k, std::string* why) {
    geometry_msgs::Pose start;
    if (!load(obj, &start)) return false;
    const Eigen::Vector2d e = offset(obj, k);
    const double x = start.position.x + e.x(), y = start.position.y + e.y();
    if (!closeGripper(obj.width + 0.015, kMaxForce)) return false;
    if (!move(topPose(x, y, kTable + kGraspHeight + 0.12), 0.1, false)) return false;
    reactive_tactile::MoveGripperResult descent;
    if (!move(topPose(x, y, kTable + kGraspHeight), 0.05, true, &descent)) return false;
    if (!closeGripper(0.0, kMaxForce)) return false;
    const bool ok = lift(obj, start, descent.final_pose, why);
    std::ostringstream s;
    s.precision(3);
    s << "; descent outcome " << static_cast<int>(descent.outcome) << " " << descent.contact_link << ", gap "
      << gripper_.getResult()->position;
    *why += s.str();
    return ok;
  }

  void run(const ObjectSpec& obj) {
    int reactive = 0, baseline = 0;
    for (int k = 0; k < trials_; ++k) {
      std::string why;
      const bool ok = reactiveTrial(obj, k, &why);
      reactive += ok;
      std::printf("[trial] %s reactive %d: %s: %s\n", obj.name, k, ok ? "LIFTED" : "FAILED", why.c_str());
      why.clear();
      const bool base = baselineTrial(obj, k, &why);
      baseline += base;
      std::printf("[trial] %s baseline %d: %s: %s\n", obj.name, k, base ? "LIFTED" : "FAILED", why.c_str());
      std::fflush(stdout);
    }
    const double rr = static_cast<double>(reactive) / trials_, br = static_cast<double>(baseline) / trials_;
    std::printf("[rates] %s: reactive %d/%d (%.0f %%), baseline %d/%d (%.0f %%), seed %d\n", obj.name, reactive,
                trials_, 100 * rr, baseline, trials_, 100 * br, seed_);
    std::fflush(stdout);
    RecordProperty(std::string(obj.name) + "_reactive", std::to_string(reactive) + "/" + std::to_string(trials_));
    RecordProperty(std::string(obj.name) + "_baseline", std::to_string(baseline) + "/" + std::to_string(trials_));
    EXPECT_GE(rr, min_reactive_rate_) << obj.name;
    EXPECT_GT(rr, br) << obj.name;
  }

  static int trials_, seed_;
  static double min_reactive_rate_;
  MoveClient move_{"move_gripper", true};
  GripperClient gripper_{"gripper_command", true};
  GraspClient grasp_{"reactive_grasp", true};
};

int Trials::trials_ = 6;
int Trials::seed_ = 1;
double Trials::min_reactive_rate_ = 0.8;

TEST_F(Trials, LightBox) { run({"light_box.yaml", "light_box", 0.045}); }
TEST_F(Trials, SoupCan) { run({"soup_can.yaml", "soup_can", 0.065}); }

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_reactive_grasp_trials");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // actionlib's client constructor waits for valid ROS time without a bound: bound it here.
  if (!ros::Time::waitForValid(ros::WallDuration(60))) {
    std::fprintf(stderr, "no /clock within 60 s: is the simulator running?\n");
    return 1;
  }
  return RUN_ALL_TESTS();
}
