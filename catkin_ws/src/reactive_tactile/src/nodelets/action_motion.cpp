#include "action_motion.h"

#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cmath>
#include <sstream>

namespace reactive_tactile {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Isometry3d nanPose() {
  Eigen::Isometry3d p;
  p.matrix().setConstant(kNaN);
  return p;
}

Eigen::Isometry3d fromMsg(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out;
  tf2::fromMsg(p, out);
  return out;
}
}  // namespace

ActionHandMotion::ActionHandMotion(ros::NodeHandle nh, const ActionMotionConfig& config)
    : config_(config), nh_(nh), tf_buffer_(ros::Duration(10.0)) {
  nh_.setCallbackQueue(&queue_);
  // The action clients are made on the first command: actionlib's client constructor blocks until ROS time is valid,
  // and under use_sim_time a nodelet constructing one in onInit would block its manager, which may be the one that
  // is to load the simulator publishing /clock.
  joints_sub_ = nh_.subscribe(config_.joint_states, 10, &ActionHandMotion::onJointStates, this);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);  // its own spinner thread
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

ActionHandMotion::~ActionHandMotion() {
  spinner_->stop();
  joints_sub_.shutdown();
}

void ActionHandMotion::onJointStates(const sensor_msgs::JointStateConstPtr& msg) {
  double gap = 0;
  int found = 0;
  for (const std::string& joint : config_.finger_joints) {
    for (size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) {
      if (msg->name[i] == joint) {
        gap += msg->position[i];
        ++found;
        break;
      }
    }
  }
  // joint_states may come from several publishers, each with some of the joints: use the complete ones only.
  if (found != static_cast<int>(config_.finger_joints.size())) return;
  std::lock_guard<std::mutex> lock(mutex_);
  joint_gap_ = gap;
  joint_gap_time_ = ros::WallTime::now();
}

template <class Client>
std::string ActionHandMotion::ensureServer(std::unique_ptr<Client>& client, const std::string& name) {
  std::ostringstream s;
  if (!client) {
    if (!ros::Time::waitForValid(ros::WallDuration(config_.server_timeout))) {
      s << "no valid ROS time (/clock under use_sim_time) within " << config_.server_timeout << " s";
      return s.str();
    }
    client = std::make_unique<Client>(nh_, name, false);
  }
  if (client->isServerConnected()) return {};
  // Bounded in wall time: waitForServer's own timeout is ROS time, which need not advance.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(config_.server_timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (client->isServerConnected()) return {};
    ros::WallDuration(0.01).sleep();
  }
  s << "action server '" << nh_.resolveName(name) << "' not available within " << config_.server_timeout << " s";
  return s.str();
}

bool ActionHandMotion::waitDone(const bool& done, double timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return done_cv_.wait_for(lock, std::chrono::duration<double>(timeout), [&] { return done || !ros::ok(); }) && done;
}

MoveResult ActionHandMotion::moveHand(const Eigen::Isometry3d& target_G_in_world, double speed, bool stop_on_contact,
                                      double max_contact_force) {
  MoveResult out;
  out.outcome = MoveOutcome::kFailed;
  if (!target_G_in_world.matrix().allFinite()) {
    out.message = "target pose is not finite";
    return out;
  }
  out.message = ensureServer(move_client_, config_.move_action);
  if (!out.message.empty()) return out;
  MoveGripperGoal goal;
  goal.target_pose.header.frame_id = config_.world_frame;
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose = tf2::toMsg(target_G_in_world);
  goal.speed = speed;
  goal.stop_on_contact = stop_on_contact;
  goal.max_contact_force = max_contact_force;
  auto done = std::make_shared<bool>(false);
  move_client_->sendGoal(goal, [this, done](const actionlib::SimpleClientGoalState&, const MoveGripperResultConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex_);
    *done = true;
    done_cv_.notify_all();
  });
  if (!waitDone(*done, config_.move_timeout)) {
    move_client_->cancelGoal();
    std::ostringstream s;
    s << "move_gripper gave no result within " << config_.move_timeout << " s; cancelled";
    out.message = s.str();
    return out;
  }
  const actionlib::SimpleClientGoalState state = move_client_->getState();
  const MoveGripperResultConstPtr result = move_client_->getResult();
  if (!result ||
      (state != actionlib::SimpleClientGoalState::SUCCEEDED && state != actionlib::SimpleClientGoalState::ABORTED)) {
    out.message = "move_gripper ended " + state.toString() + (state.getText().empty() ? "" : ": " + state.getText());
    return out;
  }
  out.message = result->message;
  out.contact_link = result->contact_link;
  out.contact_force = result->contact_force;
  switch (result->outcome) {
    case MoveGripperResult::REACHED:
      // An aborted goal with a default-constructed result is a backend error, not an arrival.
      out.outcome = state == actionlib::SimpleClientGoalState::SUCCEEDED ? MoveOutcome::kReached : MoveOutcome::kFailed;
      if (out.outcome == MoveOutcome::kFailed && out.message.empty()) out.message = "aborted: " + state.getText();
      break;
    case MoveGripperResult::CONTACT:
      out.outcome = MoveOutcome::kContact;
      break;
    case MoveGripperResult::BLOCKED:
      out.outcome = MoveOutcome::kBlocked;
      break;
    default:
      out.outcome = MoveOutcome::kFailed;
      if (out.message.empty()) out.message = "FAILED without a message";
  }
  const std::string& frame = result->final_pose.header.frame_id;
  if (frame.empty() || frame == config_.world_frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    result_pose_ = fromMsg(result->final_pose.pose);
    result_pose_stamp_ = result->final_pose.header.stamp;
    have_result_pose_ = result_pose_.matrix().allFinite();
  }
  return out;
}

GripperResult ActionHandMotion::commandGripper(double gap, double max_effort) {
  GripperResult out;
  // GripperCommand reads max_effort <= 0 as "unlimited": never send that, the goal's force limit must hold.
  if (!std::isfinite(gap) || !std::isfinite(max_effort) || max_effort <= 0) {
    std::ostringstream s;
    s << "refusing gripper command gap " << gap << " m, max_effort " << max_effort << " N (must be finite, > 0)";
    out.message = s.str();
    return out;
  }
  out.message = ensureServer(gripper_client_, config_.gripper_action);
  if (!out.message.empty()) return out;
  GripperCommandGoal goal;
  goal.position = gap;
  goal.max_effort = max_effort;
  auto done = std::make_shared<bool>(false);
  gripper_client_->sendGoal(goal,
                            [this, done](const actionlib::SimpleClientGoalState&, const GripperCommandResultConstPtr&) {
                              std::lock_guard<std::mutex> lock(mutex_);
                              *done = true;
                              done_cv_.notify_all();
                            });
  if (!waitDone(*done, config_.gripper_timeout)) {
    gripper_client_->cancelGoal();
    std::ostringstream s;
    s << "gripper_command gave no result within " << config_.gripper_timeout << " s; cancelled";
    out.message = s.str();
    return out;
  }
  const actionlib::SimpleClientGoalState state = gripper_client_->getState();
  const GripperCommandResultConstPtr result = gripper_client_->getResult();
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED || !result) {
    out.message = "gripper_command ended " + state.toString() + (state.getText().empty() ? "" : ": " + state.getText());
    return out;
  }
  out.ok = true;
  out.position = result->position;
  out.effort = result->effort;
  out.stalled = result->stalled;
  out.reached_goal = result->reached_goal;
  std::lock_guard<std::mutex> lock(mutex_);
  result_gap_ = result->position;
  return out;
}

Eigen::Isometry3d ActionHandMotion::handPose() {
  geometry_msgs::TransformStamped t;
  bool have_tf = false;
  try {
    t = tf_buffer_.lookupTransform(config_.world_frame, config_.gripper_frame, ros::Time(0));
    have_tf = true;
  } catch (const tf2::TransformException& e) {
    ROS_ERROR_THROTTLE(2.0, "reactive_grasp: no hand pose from tf (%s -> %s): %s", config_.world_frame.c_str(),
                       config_.gripper_frame.c_str(), e.what());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // A move's result is newer than the tf sample before it: right after a move, tf (a few tens of Hz) may lag.
  if (have_result_pose_ && (!have_tf || t.header.stamp < result_pose_stamp_)) return result_pose_;
  if (have_tf) return tf2::transformToEigen(t);
  return nanPose();
}

double ActionHandMotion::gripperGap() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::isfinite(joint_gap_) && (ros::WallTime::now() - joint_gap_time_).toSec() <= config_.state_timeout) {
    return joint_gap_;
  }
  if (std::isfinite(result_gap_)) return result_gap_;
  ROS_ERROR_THROTTLE(2.0,
                     "reactive_grasp: finger gap unknown: no recent joint_states with %zu finger joints and no "
                     "gripper command result yet",
                     config_.finger_joints.size());
  return kNaN;
}

}  // namespace reactive_tactile
