#include "reactive_grasp_server.h"

#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <sstream>
#include <utility>

namespace reactive_tactile {

namespace {

template <class T>
void readParam(const ros::NodeHandle& pnh, const std::string& name, T* value) {
  if (!pnh.hasParam(name)) return;
  T v;
  if (pnh.getParam(name, v)) {
    *value = v;
  } else {
    ROS_ERROR("reactive_grasp: ~%s has the wrong type; keeping %s", name.c_str(), std::to_string(*value).c_str());
  }
}

// ROS reads 1 as an int: accept ints for double parameters too.
void readParam(const ros::NodeHandle& pnh, const std::string& name, double* value) {
  if (!pnh.hasParam(name)) return;
  double d;
  int i;
  if (pnh.getParam(name, d)) {
    *value = d;
  } else if (pnh.getParam(name, i)) {
    *value = i;
  } else {
    ROS_ERROR("reactive_grasp: ~%s is not a number; keeping %g", name.c_str(), *value);
  }
}

}  // namespace

ReactiveParams loadReactiveParams(const ros::NodeHandle& pnh) {
  ReactiveParams p;
  const std::pair<const char*, double*> doubles[] = {
      {"approach_step", &p.approach_step},
      {"approach_speed", &p.approach_speed},
      {"move_speed", &p.move_speed},
      {"back_off", &p.back_off},
      {"side_step", &p.side_step},
      {"side_step_shrink", &p.side_step_shrink},
      {"goal_tolerance", &p.goal_tolerance},
      {"max_approach_angle", &p.max_approach_angle},
      {"close_step", &p.close_step},
      {"close_step_period", &p.close_step_period},
      {"close_effort", &p.close_effort},
      {"adjust_forward", &p.adjust_forward},
      {"adjust_shift", &p.adjust_shift},
      {"adjust_shift_shrink", &p.adjust_shift_shrink},
      {"firm_close_effort", &p.firm_close_effort},
      {"firm_close_settle", &p.firm_close_settle},
      {"side_grasp_forward", &p.side_grasp_forward},
      {"top_grasp_forward", &p.top_grasp_forward},
      {"empty_gap", &p.empty_gap},
      {"min_object_gap", &p.min_object_gap},
      {"max_gap", &p.max_gap},
      {"sample_timeout", &p.sample_timeout},
      {"contact/zero_sample_period", &p.contact.zero_sample_period},
      {"contact/drift_rate", &p.contact.drift_rate},
  };
  for (const auto& [name, value] : doubles) readParam(pnh, name, value);
  const std::pair<const char*, int*> ints[] = {
      {"max_approach_tries", &p.max_approach_tries},
      {"max_close_stall_steps", &p.max_close_stall_steps},
      {"max_adjust_tries", &p.max_adjust_tries},
      {"min_contact_row", &p.min_contact_row},
      {"grasp_tries", &p.grasp_tries},
      {"contact/short_reset_samples", &p.contact.short_reset_samples},
      {"contact/full_reset_samples", &p.contact.full_reset_samples},
      {"contact/edge_margin", &p.contact.edge_margin},
      {"contact/pad_margin", &p.contact.pad_margin},
      {"contact/debounce", &p.contact.debounce},
      {"contact/release", &p.contact.release},
  };
  for (const auto& [name, value] : ints) readParam(pnh, name, value);
  pnh.param("widen_on_contact", p.widen_on_contact, p.widen_on_contact);
  return p;
}

namespace {
ActionMotionConfig loadMotionConfig(const ros::NodeHandle& pnh) {
  ActionMotionConfig c;
  pnh.param("move_action", c.move_action, c.move_action);
  pnh.param("gripper_action", c.gripper_action, c.gripper_action);
  pnh.param("joint_states", c.joint_states, c.joint_states);
  pnh.param("finger_joints", c.finger_joints, c.finger_joints);
  pnh.param("world_frame", c.world_frame, c.world_frame);
  pnh.param("gripper_frame", c.gripper_frame, c.gripper_frame);
  readParam(pnh, "server_timeout", &c.server_timeout);
  readParam(pnh, "move_timeout", &c.move_timeout);
  readParam(pnh, "gripper_timeout", &c.gripper_timeout);
  readParam(pnh, "state_timeout", &c.state_timeout);
  for (double* t : {&c.server_timeout, &c.move_timeout, &c.gripper_timeout, &c.state_timeout}) {
    if (!(std::isfinite(*t) && *t > 0)) {
      ROS_ERROR("reactive_grasp: timeouts must be finite and > 0 s, not %g; using 30", *t);
      *t = 30.0;
    }
  }
  return c;
}
}  // namespace

ReactiveGraspServer::ReactiveGraspServer(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), params_(loadReactiveParams(pnh)), grasp_(params_) {
  const std::string error = params_.validate();
  if (!error.empty()) {
    // Every goal will then be refused with INVALID_GOAL naming the parameter (the state machine checks it).
    ROS_ERROR("reactive_grasp: invalid parameters: %s; every goal will be rejected", error.c_str());
  }
  readParam(pnh_, "default_approach_distance", &default_approach_distance_);
  if (!(std::isfinite(default_approach_distance_) && default_approach_distance_ > 0)) {
    ROS_ERROR("reactive_grasp: ~default_approach_distance must be > 0 m, not %g; using 0.1",
              default_approach_distance_);
    default_approach_distance_ = 0.1;
  }
  double wall_wait = 5.0;
  readParam(pnh_, "pressure_wall_timeout", &wall_wait);
  if (!(std::isfinite(wall_wait) && wall_wait >= params_.sample_timeout)) {
    ROS_ERROR("reactive_grasp: ~pressure_wall_timeout must be >= sample_timeout (%g s), not %g; using %g",
              params_.sample_timeout, wall_wait, std::max(5.0, params_.sample_timeout));
    wall_wait = std::max(5.0, params_.sample_timeout);
  }
  motion_ = std::make_unique<ActionHandMotion>(nh_, loadMotionConfig(pnh_));
  touch_ = std::make_unique<RosTouchSource>(nh_, "pressure", 500, wall_wait);
  server_ = std::make_unique<actionlib::SimpleActionServer<ReactiveGraspAction>>(
      nh_, "reactive_grasp", [this](const ReactiveGraspGoalConstPtr& goal) { execute(goal); }, false);
  server_->start();
  close_srv_ = nh_.advertiseService("compliant_close", &ReactiveGraspServer::onCompliantClose, this);
  adjust_srv_ = nh_.advertiseService("adjust_grasp_contacts", &ReactiveGraspServer::onAdjust, this);
}

ReactiveGraspServer::~ReactiveGraspServer() {
  if (server_) server_->shutdown();
}

geometry_msgs::PoseStamped ReactiveGraspServer::toPoseStamped(const Eigen::Isometry3d& pose) const {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = motion_->config().world_frame;
  p.header.stamp = ros::Time::now();
  p.pose = tf2::toMsg(pose);
  return p;
}

std::string ReactiveGraspServer::convertGoal(const ReactiveGraspGoal& goal, ReactiveGoal* out) {
  const geometry_msgs::Pose& p = goal.final_grasp_pose.pose;
  const double values[] = {p.position.x,
                           p.position.y,
                           p.position.z,
                           p.orientation.x,
                           p.orientation.y,
                           p.orientation.z,
                           p.orientation.w,
                           goal.approach_direction.x,
                           goal.approach_direction.y,
                           goal.approach_direction.z};
  for (double v : values) {
    if (!std::isfinite(v)) return "final_grasp_pose or approach_direction is not finite";
  }
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 0.01) {
    std::ostringstream s;
    s << "final_grasp_pose orientation is not a unit quaternion (norm " << norm << ")";
    return s.str();
  }
  if (std::abs(norm - 1.0) > 1e-6) {
    ROS_WARN("reactive_grasp: final_grasp_pose quaternion has norm %.6f; normalising it", norm);
  }
  q.normalize();
  Eigen::Isometry3d in_frame = Eigen::Isometry3d::Identity();
  in_frame.linear() = q.toRotationMatrix();
  in_frame.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Isometry3d world_from_frame = Eigen::Isometry3d::Identity();
  const std::string& frame = goal.final_grasp_pose.header.frame_id;
  const std::string& world = motion_->config().world_frame;
  if (!frame.empty() && frame != world) {
    try {
      world_from_frame =
          tf2::transformToEigen(motion_->tfBuffer().lookupTransform(world, frame, ros::Time(0), ros::Duration(1.0)));
    } catch (const tf2::TransformException& e) {
      return "cannot transform final_grasp_pose from '" + frame + "' to '" + world + "': " + e.what();
    }
  }
  out->grasp_pose = world_from_frame * in_frame;
  out->approach_direction =
      world_from_frame.linear() *
      Eigen::Vector3d(goal.approach_direction.x, goal.approach_direction.y, goal.approach_direction.z);
  out->approach_distance = goal.approach_distance == 0 ? default_approach_distance_ : goal.approach_distance;
  out->gripper_opening = goal.gripper_opening == 0 ? params_.max_gap : goal.gripper_opening;
  out->max_contact_force = goal.max_contact_force;
  out->side_grasp = goal.side_grasp;
  return {};
}

void ReactiveGraspServer::execute(const ReactiveGraspGoalConstPtr& goal) {
  std::lock_guard<std::mutex> lock(grasp_mutex_);
  ReactiveGraspResult result;
  ReactiveGoal core_goal;
  const std::string error = convertGoal(*goal, &core_goal);
  ReactiveResult r;
  if (!error.empty()) {
    r.error_code = ErrorCode::kInvalidGoal;
    r.error_message = error;
    r.final_pose = motion_->handPose();
    r.gripper_opening = motion_->gripperGap();
  } else {
    touch_->clear();  // samples from before the goal are not part of its stream
    auto feedback = [this](const ReactiveFeedback& f) {
      ReactiveGraspFeedback fb;
      fb.phase = static_cast<uint8_t>(f.phase);
      fb.phase_name = phaseName(f.phase);
      fb.attempt = static_cast<uint32_t>(f.attempt);
      server_->publishFeedback(fb);
    };
    auto preempt = [this] { return server_->isPreemptRequested() || !ros::ok(); };
    r = grasp_.run(core_goal, *motion_, *touch_, feedback, preempt);
  }
  result.success = r.success;
  result.error_code = static_cast<int32_t>(r.error_code);
  result.error_message = r.error_message;
  result.final_pose = toPoseStamped(r.final_pose);
  result.gripper_opening = r.gripper_opening;
  result.l_touching_cells = r.l_touching_cells;
  result.r_touching_cells = r.r_touching_cells;
  const std::string text = std::string(errorCodeName(r.error_code)) + ": " + r.error_message;
  ROS_INFO("reactive_grasp: steps: %s", r.logSummary().c_str());
  if (r.success) {
    ROS_INFO("reactive_grasp: %s (%d attempt(s))", text.c_str(), r.grasp_attempts);
    server_->setSucceeded(result, text);
  } else if (r.error_code == ErrorCode::kPreempted) {
    ROS_INFO("reactive_grasp: %s", text.c_str());
    server_->setPreempted(result, text);
  } else {
    ROS_WARN("reactive_grasp: %s", text.c_str());
    server_->setAborted(result, text);
  }
}

bool ReactiveGraspServer::onCompliantClose(CompliantClose::Request& req, CompliantClose::Response& res) {
  std::unique_lock<std::mutex> lock(grasp_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    res.success = false;
    res.message = "busy: a reactive grasp is running";
    return true;
  }
  touch_->clear();
  const ReactiveResult r = grasp_.compliantClose(req.max_contact_force, *motion_, *touch_);
  res.success = r.success;
  res.message = std::string(errorCodeName(r.error_code)) + ": " + r.error_message;
  res.gripper_opening = r.gripper_opening;
  return true;
}

bool ReactiveGraspServer::onAdjust(AdjustGraspContacts::Request& req, AdjustGraspContacts::Response& res) {
  std::unique_lock<std::mutex> lock(grasp_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    res.success = false;
    res.message = "busy: a reactive grasp is running";
    return true;
  }
  AdjustGoal goal;
  goal.side_grasp = req.side_grasp;
  goal.max_contact_force = req.max_contact_force;
  goal.gripper_opening = params_.max_gap;
  // Samples queued since the last call are kept: the detector continues its stream from compliant_close.
  const ReactiveResult r = grasp_.adjustGrasp(goal, *motion_, *touch_);
  res.success = r.success;
  res.message = std::string(errorCodeName(r.error_code)) + ": " + r.error_message;
  res.final_pose = toPoseStamped(r.final_pose);
  return true;
}

}  // namespace reactive_tactile
