#include "pick_executive.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pick_executive {

static_assert(PickupFeedback::VERDICT == static_cast<uint8_t>(Phase::kVerdict), "Phase mirrors Pickup.action");
static_assert(PickupFeedback::MOVE_TO_NEW_PREGRASP == static_cast<uint8_t>(Phase::kMoveToNewPregrasp),
              "Phase mirrors Pickup.action");

namespace {

constexpr double kPoll = 0.005;  // s (wall) between checks of a running wait

geometry_msgs::PoseStamped toMsg(const Eigen::Isometry3d& pose, const std::string& frame) {
  geometry_msgs::PoseStamped m;
  m.header.frame_id = frame;
  const Eigen::Quaterniond q(pose.linear());
  m.pose.position.x = pose.translation().x();
  m.pose.position.y = pose.translation().y();
  m.pose.position.z = pose.translation().z();
  m.pose.orientation.x = q.x();
  m.pose.orientation.y = q.y();
  m.pose.orientation.z = q.z();
  m.pose.orientation.w = q.w();
  return m;
}

Eigen::Quaterniond quaternionOf(const geometry_msgs::Pose& p) {
  return Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
}

Eigen::Isometry3d fromMsg(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = quaternionOf(p).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

std::string moveOutcomeName(uint8_t outcome) {
  switch (outcome) {
    case reactive_tactile::MoveGripperResult::REACHED:
      return "REACHED";
    case reactive_tactile::MoveGripperResult::CONTACT:
      return "CONTACT";
    case reactive_tactile::MoveGripperResult::BLOCKED:
      return "BLOCKED";
    default:
      return "FAILED";
  }
}

}  // namespace

PickExecutive::PickExecutive(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  pnh_.param("frame", frame_, std::string("base_footprint"));
  pnh_.param("table_height", workspace_.table_height, workspace_.table_height);
  std::vector<double> centre{workspace_.centre.x(), workspace_.centre.y()};
  std::vector<double> robot{workspace_.robot.x(), workspace_.robot.y()};
  pnh_.param("workspace_centre", centre, centre);
  pnh_.param("robot_position", robot, robot);
  if (centre.size() == 2) workspace_.centre = Eigen::Vector2d(centre[0], centre[1]);
  if (robot.size() == 2) workspace_.robot = Eigen::Vector2d(robot[0], robot[1]);
  if (centre.size() != 2 || robot.size() != 2)
    ROS_ERROR("pick_executive: ~workspace_centre and ~robot_position need 2 values [x, y]; keeping the defaults");
  pnh_.param("fingertip_offset", workspace_.fingertip_offset, workspace_.fingertip_offset);
  pnh_.param("top_clearance", workspace_.top_clearance, workspace_.top_clearance);
  pnh_.param("side_clearance", workspace_.side_clearance, workspace_.side_clearance);
  pnh_.param("side_standoff", workspace_.side_standoff, workspace_.side_standoff);
  pnh_.param("backoff", backoff_, backoff_);
  pnh_.param("max_lift", max_lift_, max_lift_);
  pnh_.param("move_speed", move_speed_, move_speed_);
  pnh_.param("max_contact_force", max_contact_force_, max_contact_force_);
  pnh_.param("max_gap", max_gap_, max_gap_);
  pnh_.param("min_opening", min_opening_, min_opening_);
  pnh_.param("opening_margin", opening_margin_, opening_margin_);
  pnh_.param("empty_gap", hold_.empty_gap, hold_.empty_gap);
  pnh_.param("min_object_gap", hold_.min_object_gap, hold_.min_object_gap);
  pnh_.param("require_pads", hold_.require_pads, hold_.require_pads);
  pnh_.param("pad_margin", pad_margin_, pad_margin_);
  pnh_.param("baseline_samples", baseline_samples_, baseline_samples_);
  pnh_.param("server_timeout", server_timeout_, server_timeout_);
  pnh_.param("move_timeout", move_timeout_, move_timeout_);
  pnh_.param("gripper_timeout", gripper_timeout_, gripper_timeout_);
  pnh_.param("cloud_timeout", cloud_timeout_, cloud_timeout_);
  pnh_.param("adjust_timeout", adjust_timeout_, adjust_timeout_);
  pnh_.param("grasp_timeout", grasp_timeout_, grasp_timeout_);
  pnh_.param("state_timeout", state_timeout_, state_timeout_);
  finger_joints_ = {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"};
  pnh_.param("finger_joints", finger_joints_, finger_joints_);
  const std::string ws_error = workspace_.validate();
  if (!ws_error.empty()) ROS_ERROR("pick_executive: %s: TOP and SIDE goals will be rejected", ws_error.c_str());

  joint_sub_ = nh_.subscribe("joint_states", 10, &PickExecutive::onJointStates, this);
  pressure_sub_ = nh_.subscribe("pressure", 50, &PickExecutive::onPressure, this);
  server_ = std::make_unique<actionlib::SimpleActionServer<PickupAction>>(
      nh_, "pickup", [this](const PickupGoalConstPtr& goal) { execute(goal); }, false);
  server_->start();
  ROS_INFO("pick_executive: serving %s (pregrasps in '%s', table at %.3f m)",
           ros::names::resolve(nh_.getNamespace(), "pickup").c_str(), frame_.c_str(), workspace_.table_height);
}

PickExecutive::~PickExecutive() {
  if (server_) server_->shutdown();
}

void PickExecutive::onCloud(const sensor_msgs::PointCloud2ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_cloud_ = msg;
}

void PickExecutive::onJointStates(const sensor_msgs::JointStateConstPtr& msg) {
  double gap = 0.0;
  size_t found = 0;
  for (size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) {
    if (std::find(finger_joints_.begin(), finger_joints_.end(), msg->name[i]) != finger_joints_.end()) {
      gap += msg->position[i];
      ++found;
    }
  }
  if (found != finger_joints_.size()) return;  // another joint_states publisher: not ours
  std::lock_guard<std::mutex> lock(mutex_);
  latest_gap_ = gap;
  latest_gap_stamp_ = msg->header.stamp;
}

void PickExecutive::onPressure(const reactive_tactile::PressureStateConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  pressure_.push_back(msg);
  while (pressure_.size() > 100) pressure_.pop_front();
}

bool PickExecutive::preemptRequested() const { return server_->isPreemptRequested() || !ros::ok(); }

void PickExecutive::startPhase(Phase phase) {
  phase_ = phase;
  phase_start_ = ros::Time::now();
  PickupFeedback fb;
  fb.phase = static_cast<uint8_t>(phase);
  fb.phase_name = phaseName(phase);
  server_->publishFeedback(fb);
  ROS_INFO("pick_executive: %s", fb.phase_name.c_str());
}

void PickExecutive::endPhase(PickupResult* result) {
  result->phase_names.push_back(phaseName(phase_));
  result->phase_times.push_back((ros::Time::now() - phase_start_).toSec());
}

template <class Client>
PickExecutive::Status PickExecutive::waitForServer(Client& client, const std::string& name, int32_t code) {
  // Wall-bounded: waitForServer's own timeout is ROS time, which stops with a stopped simulator.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(server_timeout_);
  while (!client.isServerConnected()) {
    if (preemptRequested()) return {PickupResult::PREEMPTED, "preempted while waiting for " + name};
    if (ros::WallTime::now() > deadline)
      return {code, "no '" + name + "' action server within " + std::to_string(server_timeout_) + " s"};
    ROS_WARN_THROTTLE(5.0, "pick_executive: waiting for the '%s' action server", name.c_str());
    ros::WallDuration(0.02).sleep();
  }
  return {};
}

PickExecutive::Status PickExecutive::ensureClients(bool need_reactive) {
  if (!move_client_) move_client_ = std::make_unique<MoveClient>(nh_, "move_gripper", false);
  if (!gripper_client_) gripper_client_ = std::make_unique<GripperClient>(nh_, "gripper_command", false);
  if (!adjust_client_) adjust_client_ = std::make_unique<AdjustClient>(nh_, "adjust_grasp", false);
  if (need_reactive && !reactive_client_)
    reactive_client_ = std::make_unique<ReactiveClient>(nh_, "reactive_grasp", false);
  Status s = waitForServer(*move_client_, "move_gripper", PickupResult::MOTION_BLOCKED);
  if (s.ok()) s = waitForServer(*gripper_client_, "gripper_command", PickupResult::MOTION_BLOCKED);
  if (s.ok()) s = waitForServer(*adjust_client_, "adjust_grasp", PickupResult::NO_VIABLE_GRASP);
  if (s.ok() && need_reactive) s = waitForServer(*reactive_client_, "reactive_grasp", PickupResult::TACTILE_FAILURE);
  return s;
}

template <class Client>
PickExecutive::Status PickExecutive::waitDone(Client& client, const std::string& what, double wall_timeout,
                                              int32_t timeout_code) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (!client.getState().isDone()) {
    if (preemptRequested()) {
      client.cancelGoal();
      return {PickupResult::PREEMPTED, "preempted during " + what};
    }
    if (ros::WallTime::now() > deadline) {
      client.cancelGoal();
      return {timeout_code, what + ": no result within " + std::to_string(wall_timeout) + " s (wall)"};
    }
    ros::WallDuration(kPoll).sleep();
  }
  if (!client.getResult())
    return {timeout_code, what + ": ended without a result (" + client.getState().toString() + ")"};
  return {};
}

PickExecutive::Status PickExecutive::move(const geometry_msgs::PoseStamped& target, bool guarded,
                                          const std::string& what, reactive_tactile::MoveGripperResult* out) {
  reactive_tactile::MoveGripperGoal goal;
  goal.target_pose = target;
  goal.target_pose.header.stamp = ros::Time::now();
  goal.speed = move_speed_;
  goal.stop_on_contact = guarded;
  // Guarded: the backend's own contact threshold (a free move should touch nothing). Unguarded (lift): the grasp's
  // force limit, so a snag stops the hand instead of dragging the table.
  goal.max_contact_force = guarded ? 0.0 : max_contact_force_;
  move_client_->sendGoal(goal);
  Status s = waitDone(*move_client_, what, move_timeout_, PickupResult::MOTION_BLOCKED);
  if (!s.ok()) return s;
  *out = *move_client_->getResult();
  return {};
}

PickExecutive::Status PickExecutive::commandGripper(double gap, double effort,
                                                    reactive_tactile::GripperCommandResult* out) {
  reactive_tactile::GripperCommandGoal goal;
  goal.position = gap;
  goal.max_effort = effort;
  gripper_client_->sendGoal(goal);
  Status s = waitDone(*gripper_client_, "gripper_command", gripper_timeout_, PickupResult::MOTION_BLOCKED);
  if (!s.ok()) return s;
  *out = *gripper_client_->getResult();
  return {};
}

PickExecutive::Status PickExecutive::sense(const ros::Time& after, sensor_msgs::PointCloud2ConstPtr* cloud) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_cloud_.reset();
  }
  // Subscribed only while needed: with nothing listening the stereo chain renders and computes nothing.
  cloud_sub_ = nh_.subscribe("cloud", 1, &PickExecutive::onCloud, this);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(cloud_timeout_);
  Status s;
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (latest_cloud_ && latest_cloud_->header.stamp > after) {
        *cloud = latest_cloud_;
        break;
      }
    }
    if (preemptRequested()) {
      s = {PickupResult::PREEMPTED, "preempted while waiting for a cloud"};
      break;
    }
    if (ros::WallTime::now() > deadline) {
      s = {PickupResult::NOTHING_SEEN, "no cloud on '" + cloud_sub_.getTopic() + "' stamped after the move within " +
                                           std::to_string(cloud_timeout_) + " s (wall)"};
      break;
    }
    ROS_WARN_THROTTLE(5.0, "pick_executive: waiting for a cloud on %s", cloud_sub_.getTopic().c_str());
    ros::WallDuration(kPoll).sleep();
  }
  cloud_sub_.shutdown();
  if (!s.ok() || !hold_.require_pads) return s;

  // Pad baselines of the free hand, for the verdict after the lift.
  const ros::WallTime pad_deadline = ros::WallTime::now() + ros::WallDuration(state_timeout_);
  while (true) {
    std::vector<std::vector<int16_t>> l, r;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& p : pressure_) {
        if (p->header.stamp <= after) continue;
        l.push_back(p->l_finger_tip);
        r.push_back(p->r_finger_tip);
      }
    }
    if (static_cast<int>(l.size()) >= baseline_samples_) {
      l_baseline_ = baselineOf(l);
      r_baseline_ = baselineOf(r);
      return {};
    }
    if (preemptRequested()) return {PickupResult::PREEMPTED, "preempted while waiting for pressure"};
    if (ros::WallTime::now() > pad_deadline)
      return {PickupResult::TACTILE_FAILURE, "only " + std::to_string(l.size()) + " pressure samples on '" +
                                                 pressure_sub_.getTopic() + "' after the move (need " +
                                                 std::to_string(baseline_samples_) + " for the pad baseline)"};
    ros::WallDuration(kPoll).sleep();
  }
}

PickExecutive::Status PickExecutive::adjust(uint8_t mode, const geometry_msgs::PoseStamped& intended,
                                            const sensor_msgs::PointCloud2ConstPtr& cloud,
                                            grasp_adjust::GraspCandidate* best) {
  grasp_adjust::AdjustGraspGoal goal;
  goal.intended_pose = intended;
  goal.intended_pose.header.stamp = ros::Time(0);  // latest transform: the frames involved are static
  goal.mode = mode;
  // The fresh cloud goes in the goal: the server's own latest cloud might still be the one from before the move.
  goal.cloud = *cloud;
  goal.has_table = true;
  goal.table_height = workspace_.table_height;
  goal.max_results = 5;
  const std::string what = mode == grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH ? "GLOBAL_SEARCH" : "LOCAL_SEARCH";
  adjust_client_->sendGoal(goal);
  Status s = waitDone(*adjust_client_, "adjust_grasp " + what, adjust_timeout_, PickupResult::NO_VIABLE_GRASP);
  if (!s.ok()) return s;
  const auto r = adjust_client_->getResult();
  using AR = grasp_adjust::AdjustGraspResult;
  const std::string msg = "adjust_grasp " + what + ": code " + std::to_string(r->error_code) + ": " + r->error_message;
  switch (r->error_code) {
    case AR::SUCCESS:
      if (r->grasps.empty()) return {PickupResult::NO_VIABLE_GRASP, "adjust_grasp " + what + ": no grasps returned"};
      *best = r->grasps.front();
      ROS_INFO("pick_executive: %s: %zu grasps, best cost %.3f, opening %.3f m, %.1f ms", what.c_str(),
               r->grasps.size(), best->cost, best->gripper_opening, r->search_time * 1e3);
      return {};
    case AR::NO_CLOUD:
    case AR::STALE_CLOUD:
    case AR::EMPTY_CLOUD:
      return {PickupResult::NOTHING_SEEN, msg};
    case AR::PREEMPTED:
      return {PickupResult::PREEMPTED, msg};
    default:
      return {PickupResult::NO_VIABLE_GRASP, msg};
  }
}

double PickExecutive::openingFor(const grasp_adjust::GraspCandidate& grasp) const {
  // The planner's opening is the object's width in the space box plus its margin; 0 (unknown) means wide open.
  if (!(grasp.gripper_opening > 0)) return max_gap_;
  return std::clamp(grasp.gripper_opening + opening_margin_, min_opening_, max_gap_);
}

PickExecutive::Status PickExecutive::graspReactive(const grasp_adjust::GraspCandidate& grasp,
                                                   geometry_msgs::PoseStamped* hand) {
  reactive_tactile::ReactiveGraspGoal goal;
  goal.final_grasp_pose = grasp.pose;
  goal.final_grasp_pose.header.stamp = ros::Time(0);
  goal.approach_distance = backoff_;  // from the pregrasp we are at, along Gx
  goal.gripper_opening = openingFor(grasp);
  goal.max_contact_force = max_contact_force_;
  goal.side_grasp = !isTopGrasp(fromMsg(grasp.pose.pose));
  reactive_client_->sendGoal(goal);
  Status s = waitDone(*reactive_client_, "reactive_grasp", grasp_timeout_, PickupResult::TACTILE_FAILURE);
  if (!s.ok()) return s;
  const auto r = reactive_client_->getResult();
  using RR = reactive_tactile::ReactiveGraspResult;
  const std::string msg = "reactive_grasp: code " + std::to_string(r->error_code) + ": " + r->error_message;
  if (r->success && r->error_code == RR::SUCCESS) {
    *hand = r->final_pose;
    return {};
  }
  if (r->error_code == RR::PREEMPTED) return {PickupResult::PREEMPTED, msg};
  if (r->error_code == RR::MOTION_FAILED) return {PickupResult::MOTION_BLOCKED, msg};
  return {PickupResult::TACTILE_FAILURE, r->success ? msg : msg + " (no object between the pads)"};
}

PickExecutive::Status PickExecutive::graspPlain(const grasp_adjust::GraspCandidate& grasp,
                                                geometry_msgs::PoseStamped* hand) {
  reactive_tactile::GripperCommandResult g;
  Status s = commandGripper(openingFor(grasp), max_contact_force_, &g);
  if (!s.ok()) return s;
  reactive_tactile::MoveGripperResult m;
  // Guarded as in grasp_demo: a finger landing on the object stops the hand there, and the close follows anyway.
  s = move(grasp.pose, true, "move to the grasp", &m);
  if (!s.ok()) return s;
  if (m.outcome != reactive_tactile::MoveGripperResult::REACHED &&
      m.outcome != reactive_tactile::MoveGripperResult::CONTACT)
    return {PickupResult::MOTION_BLOCKED, "move to the grasp: " + moveOutcomeName(m.outcome) + ": " + m.message};
  s = commandGripper(0.0, max_contact_force_, &g);
  if (!s.ok()) return s;
  if (!(g.position > hold_.empty_gap + hold_.min_object_gap))
    return {PickupResult::TACTILE_FAILURE, "plain close ended at " + std::to_string(g.position) + " m: missed"};
  *hand = m.final_pose;
  return {};
}

PickExecutive::Status PickExecutive::verdict(const ros::Time& after) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(state_timeout_);
  HoldEvidence ev;
  while (true) {
    bool gap_fresh = false, pressure_fresh = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      gap_fresh = latest_gap_stamp_ > after;
      ev.gap = latest_gap_;
      if (!pressure_.empty() && pressure_.back()->header.stamp > after) {
        pressure_fresh = true;
        ev.pads_known = !l_baseline_.empty() && !r_baseline_.empty();
        ev.left_pad = padTouched(l_baseline_, pressure_.back()->l_finger_tip, pad_margin_);
        ev.right_pad = padTouched(r_baseline_, pressure_.back()->r_finger_tip, pad_margin_);
      }
    }
    if (gap_fresh && (pressure_fresh || !hold_.require_pads)) break;
    if (preemptRequested()) return {PickupResult::PREEMPTED, "preempted during the verdict"};
    if (ros::WallTime::now() > deadline) {
      return {gap_fresh ? PickupResult::TACTILE_FAILURE : PickupResult::MOTION_BLOCKED,
              gap_fresh ? "no pressure sample after the lift" : "no joint_states of the fingers after the lift"};
    }
    ros::WallDuration(kPoll).sleep();
  }
  const HoldVerdict v = judgeHold(ev, hold_);
  ROS_INFO("pick_executive: verdict: %s", v.reason.c_str());
  if (!v.held) return {PickupResult::DROPPED_AFTER_LIFT, "after the lift: " + v.reason};
  return {};
}

void PickExecutive::execute(const PickupGoalConstPtr& goal) {
  PickupResult result;
  const Status s = run(*goal, &result);
  result.success = s.ok();
  result.error_code = s.code;
  result.error_message = s.message;
  if (s.ok()) {
    ROS_INFO("pick_executive: pickup succeeded");
    server_->setSucceeded(result);
  } else if (s.code == PickupResult::PREEMPTED) {
    ROS_WARN("pick_executive: %s", s.message.c_str());
    server_->setPreempted(result, s.message);
  } else {
    ROS_ERROR_THROTTLE(1.0, "pick_executive: pickup failed (%d): %s", s.code, s.message.c_str());
    server_->setAborted(result, s.message);
  }
}

PickExecutive::Status PickExecutive::run(const PickupGoal& goal, PickupResult* result) {
  // --- Goal checks: nothing moves for an invalid goal.
  const double lift = goal.lift_height == 0.0 ? 0.1 : goal.lift_height;
  if (!std::isfinite(lift) || lift < 0 || lift > max_lift_)
    return {PickupResult::INVALID_GOAL,
            "lift_height " + std::to_string(goal.lift_height) + " outside [0, " + std::to_string(max_lift_) + "] m"};
  geometry_msgs::PoseStamped pregrasp;
  if (goal.pregrasp == PickupGoal::TOP || goal.pregrasp == PickupGoal::SIDE) {
    const std::string e = workspace_.validate();
    if (!e.empty()) return {PickupResult::INVALID_GOAL, e};
    pregrasp = toMsg(goal.pregrasp == PickupGoal::TOP ? topPregrasp(workspace_) : sidePregrasp(workspace_), frame_);
  } else if (goal.pregrasp == PickupGoal::GIVEN) {
    const auto& p = goal.given_pregrasp.pose;
    const std::string e = validatePose(Eigen::Vector3d(p.position.x, p.position.y, p.position.z), quaternionOf(p));
    if (!e.empty()) return {PickupResult::INVALID_GOAL, "given_pregrasp: " + e};
    if (goal.given_pregrasp.header.frame_id.empty())
      return {PickupResult::INVALID_GOAL, "given_pregrasp: empty frame_id"};
    pregrasp = goal.given_pregrasp;
  } else {
    return {PickupResult::INVALID_GOAL,
            "unknown pregrasp " + std::to_string(goal.pregrasp) + " (TOP 0, SIDE 1, GIVEN 2)"};
  }
  Status s = ensureClients(goal.use_reactive);
  if (!s.ok()) return s;

  // --- Pregrasp: open wide (the camera sees between the fingers, and the pad baselines need free pads).
  startPhase(Phase::kMoveToPregrasp);
  reactive_tactile::GripperCommandResult g;
  s = commandGripper(max_gap_, max_contact_force_, &g);
  reactive_tactile::MoveGripperResult m;
  if (s.ok()) s = move(pregrasp, true, "move to the pregrasp", &m);
  if (s.ok() && m.outcome != reactive_tactile::MoveGripperResult::REACHED)
    s = {PickupResult::MOTION_BLOCKED, "move to the pregrasp: " + moveOutcomeName(m.outcome) + ": " + m.message};
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kSense);
  sensor_msgs::PointCloud2ConstPtr cloud;
  s = sense(ros::Time::now(), &cloud);
  endPhase(result);
  if (!s.ok()) return s;

  // The grasp a pregrasp stands for: backoff ahead along Gx (the searches start there, at the object's height).
  grasp_adjust::GraspCandidate chosen;
  chosen.pose = toMsg(backOff(fromMsg(pregrasp.pose), -backoff_), pregrasp.header.frame_id);
  if (goal.use_global) {
    startPhase(Phase::kGlobalSearch);
    s = adjust(grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH, chosen.pose, cloud, &chosen);
    endPhase(result);
    if (!s.ok()) return s;

    startPhase(Phase::kMoveToNewPregrasp);
    s = move(toMsg(backOff(fromMsg(chosen.pose.pose), backoff_), chosen.pose.header.frame_id), true,
             "move to the new pregrasp", &m);
    if (s.ok() && m.outcome != reactive_tactile::MoveGripperResult::REACHED)
      s = {PickupResult::MOTION_BLOCKED, "move to the new pregrasp: " + moveOutcomeName(m.outcome) + ": " + m.message};
    endPhase(result);
    if (!s.ok()) return s;

    startPhase(Phase::kSense);
    s = sense(ros::Time::now(), &cloud);
    endPhase(result);
    if (!s.ok()) return s;
  }

  startPhase(Phase::kLocalSearch);
  s = adjust(grasp_adjust::AdjustGraspGoal::LOCAL_SEARCH, chosen.pose, cloud, &chosen);
  endPhase(result);
  if (!s.ok()) return s;
  result->chosen_grasp = chosen.pose;

  startPhase(Phase::kGrasp);
  geometry_msgs::PoseStamped hand;
  s = goal.use_reactive ? graspReactive(chosen, &hand) : graspPlain(chosen, &hand);
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kLift);
  geometry_msgs::PoseStamped up = hand;  // world or base_footprint: both z up
  up.pose.position.z += lift;
  s = move(up, false, "lift", &m);
  if (s.ok() && m.outcome != reactive_tactile::MoveGripperResult::REACHED)
    s = {PickupResult::MOTION_BLOCKED, "lift: " + moveOutcomeName(m.outcome) + ": " + m.message};
  const ros::Time lifted = ros::Time::now();
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kVerdict);
  s = verdict(lifted);
  endPhase(result);
  return s;
}

}  // namespace pick_executive
