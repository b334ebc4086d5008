#include "pick_executive.h"

#include <grasp_adjust/prepared_cloud.h>
#include <pcl/common/transforms.h>
#include <pcl_conversions/pcl_conversions.h>
#include <stereo_msgs/DisparityImage.h>

#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pick_executive {

static_assert(PickupFeedback::VERDICT == static_cast<uint8_t>(Phase::kVerdict), "Phase mirrors Pickup.action");
static_assert(PickupFeedback::MOVE_TO_NEW_PREGRASP == static_cast<uint8_t>(Phase::kMoveToNewPregrasp),
              "Phase mirrors Pickup.action");

namespace {

constexpr double kPoll = 0.001;  // s (wall) between checks of a running wait (it adds to the frame-to-grasp latency)

geometry_msgs::PoseStamped toMsg(const Eigen::Isometry3d& pose, const std::string& frame) {
  geometry_msgs::PoseStamped m;
  m.header.frame_id = frame;
  m.pose = tf2::toMsg(pose);
  return m;
}

Eigen::Quaterniond quaternionOf(const geometry_msgs::Pose& p) {
  Eigen::Quaterniond q;
  tf2::fromMsg(p.orientation, q);
  return q;
}

/// Poses from other nodes may carry a quaternion off unit norm by rounding (validated to 1e-3 where it matters):
/// normalised before it becomes a rotation matrix.
Eigen::Isometry3d fromMsg(const geometry_msgs::Pose& p) {
  geometry_msgs::Pose unit = p;
  unit.orientation = tf2::toMsg(quaternionOf(p).normalized());
  Eigen::Isometry3d out;
  tf2::fromMsg(unit, out);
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
  std::vector<double> bin{bin_position_.x(), bin_position_.y(), bin_position_.z()};
  pnh_.param("bin_position", bin, bin);
  if (bin.size() == 3 && std::isfinite(bin[0]) && std::isfinite(bin[1]) && std::isfinite(bin[2]))
    bin_position_ = Eigen::Vector3d(bin[0], bin[1], bin[2]);
  else
    ROS_ERROR("pick_executive: ~bin_position needs 3 finite values [x, y, z]; keeping the default");
  pnh_.param("bin_spread", bin_spread_, bin_spread_);
  if (!(bin_spread_ >= 0 && bin_spread_ <= 0.5)) {
    ROS_ERROR("pick_executive: ~bin_spread must be within 0..0.5 m; using 0.09");
    bin_spread_ = 0.09;
  }
  pnh_.param("carry_height", carry_height_, carry_height_);
  pnh_.param("approach_backoff", approach_backoff_, approach_backoff_);
  pnh_.param("carry_force", carry_force_, carry_force_);
  pnh_.param("hold_force", hold_force_, hold_force_);
  pnh_.param("loaded_position_tolerance", loaded_position_tolerance_, loaded_position_tolerance_);
  pnh_.param("loaded_angle_tolerance", loaded_angle_tolerance_, loaded_angle_tolerance_);
  if (!(loaded_position_tolerance_ >= 0) || !(loaded_angle_tolerance_ >= 0) ||
      !std::isfinite(loaded_position_tolerance_ + loaded_angle_tolerance_)) {
    ROS_ERROR("pick_executive: ~loaded_position_tolerance and ~loaded_angle_tolerance must be >= 0; using 0.03, 0.1");
    loaded_position_tolerance_ = 0.03;
    loaded_angle_tolerance_ = 0.1;
  }
  if (!(carry_force_ > 0) || !std::isfinite(carry_force_)) {
    ROS_ERROR("pick_executive: ~carry_force must be a positive force; using 60 N");
    carry_force_ = 60.0;
  }
  if (!(hold_force_ > 0) || !std::isfinite(hold_force_)) {
    ROS_ERROR("pick_executive: ~hold_force must be a positive force; using 50 N");
    hold_force_ = 50.0;
  }
  if (!(approach_backoff_ >= 0) || !std::isfinite(approach_backoff_)) {
    ROS_ERROR("pick_executive: ~approach_backoff must be a non-negative distance; using 0.2");
    approach_backoff_ = 0.2;
  }
  pnh_.param("transfer_speed", transfer_speed_, transfer_speed_);
  pnh_.param("clear_lift", clear_lift_, clear_lift_);
  pnh_.param("max_consecutive_failures", max_consecutive_failures_, max_consecutive_failures_);
  pnh_.param("max_attempts", max_attempts_, max_attempts_);
  pnh_.param("regrasps", regrasps_, regrasps_);
  if (regrasps_ < 0 || regrasps_ > 3) {
    ROS_ERROR("pick_executive: ~regrasps must be 0-3, not %d; using 1", regrasps_);
    regrasps_ = 1;
  }
  pnh_.param("detour_blocked", detour_blocked_, detour_blocked_);
  pnh_.param("local_replans", local_replans_, local_replans_);
  if (local_replans_ < 0 || local_replans_ > 3) {
    ROS_ERROR("pick_executive: ~local_replans must be 0-3, not %d; using 1", local_replans_);
    local_replans_ = 1;
  }
  if (!(transfer_speed_ > 0) || !std::isfinite(carry_height_) || !(clear_lift_ > 0) || max_consecutive_failures_ < 1 ||
      max_attempts_ < 1) {
    ROS_ERROR(
        "pick_executive: ~transfer_speed and ~clear_lift must be positive, ~carry_height finite, "
        "~max_consecutive_failures and ~max_attempts at least 1; using the defaults");
    transfer_speed_ = 0.1;
    carry_height_ = 1.25;
    clear_lift_ = 0.1;
    max_consecutive_failures_ = 2;
    max_attempts_ = 20;
  }
  // AUTO pregrasp (issue 8): clusters of the head cloud above the table, in the region around the workspace centre.
  std::vector<double> half{tabletop_.half_size.x(), tabletop_.half_size.y()};
  pnh_.param("auto_region_half_size", half, half);
  if (half.size() == 2) tabletop_.half_size = Eigen::Vector2d(half[0], half[1]);
  pnh_.param("auto_min_height", tabletop_.min_height, tabletop_.min_height);
  pnh_.param("auto_max_height", tabletop_.max_height, tabletop_.max_height);
  pnh_.param("auto_voxel", tabletop_.voxel, tabletop_.voxel);
  pnh_.param("auto_cluster_tolerance", tabletop_.tolerance, tabletop_.tolerance);
  pnh_.param("auto_min_points", tabletop_.min_points, tabletop_.min_points);
  pnh_.param("auto_well_seen_points", tabletop_.well_seen_points, tabletop_.well_seen_points);
  pnh_.param("auto_top_band", tabletop_.top_band, tabletop_.top_band);
  pnh_.param("auto_grasp_depth", auto_depth_, auto_depth_);
  pnh_.param("auto_give_up", auto_give_up_, auto_give_up_);
  pnh_.param("auto_clearance", auto_clearance_, auto_clearance_);
  pnh_.param("auto_clearance_points", auto_clearance_points_, auto_clearance_points_);
  pnh_.param("auto_squeeze_elongation", auto_squeeze_elongation_, auto_squeeze_elongation_);
  pnh_.param("auto_squeeze_max_angle", auto_squeeze_max_angle_, auto_squeeze_max_angle_);
  pnh_.param("auto_squeeze_fill", auto_squeeze_fill_, auto_squeeze_fill_);
  pnh_.param("auto_squeeze_width_slack", auto_squeeze_width_slack_, auto_squeeze_width_slack_);
  pnh_.param("auto_squeeze_first_angle", auto_squeeze_first_angle_, auto_squeeze_first_angle_);
  pnh_.param("top_squeeze", top_squeeze_, top_squeeze_);
  pnh_.param("side_squeeze", side_squeeze_, side_squeeze_);
  pnh_.param("side_max_turn", side_max_turn_, side_max_turn_);
  if (!(side_max_turn_ > 0 && side_max_turn_ <= M_PI + 1e-4)) {
    ROS_ERROR("pick_executive: ~side_max_turn %g rad outside (0, pi]; back to 50 deg", side_max_turn_);
    side_max_turn_ = 50.0 * M_PI / 180.0;
  }
  const std::string tt_error = tabletop_.validate();
  if (!tt_error.empty() || half.size() != 2 || !(auto_depth_ >= 0) || auto_give_up_ < 1 ||
      !(auto_clearance_ >= 0 && auto_clearance_ < 0.1) || auto_clearance_points_ < 0 ||
      !(auto_squeeze_elongation_ >= 1) || !(auto_squeeze_max_angle_ > 0 && auto_squeeze_max_angle_ < M_PI / 2) ||
      !(auto_squeeze_fill_ > 0) || !(auto_squeeze_width_slack_ >= 0 && auto_squeeze_width_slack_ < 0.05) ||
      !(auto_squeeze_first_angle_ > 0 && auto_squeeze_first_angle_ <= auto_squeeze_max_angle_)) {
    ROS_ERROR("pick_executive: %s; AUTO parameters back to their defaults",
              tt_error.empty() ? "~auto_region_half_size needs 2 values, ~auto_grasp_depth >= 0, ~auto_give_up >= 1, "
                                 "~auto_clearance in [0, 0.1) m, ~auto_clearance_points >= 0, "
                                 "~auto_squeeze_elongation >= 1 (inf: never bounded), "
                                 "~auto_squeeze_max_angle in (0, pi/2) rad, ~auto_squeeze_fill > 0 (above 1: "
                                 "never), ~auto_squeeze_width_slack in [0, 0.05) m, ~auto_squeeze_first_angle in "
                                 "(0, ~auto_squeeze_max_angle] rad"
                               : tt_error.c_str());
    tabletop_ = TabletopParams();
    auto_depth_ = 0.03;
    auto_give_up_ = 2;
    auto_clearance_ = 0.01;
    auto_clearance_points_ = 5;
    auto_squeeze_elongation_ = 1.5;
    auto_squeeze_max_angle_ = M_PI / 6;
    auto_squeeze_fill_ = 0.86;
    auto_squeeze_width_slack_ = 0.015;
    auto_squeeze_first_angle_ = 10.0 * M_PI / 180;
  }
  // AIMED_OBJECT targets.
  pnh_.param("target_margin", target_margin_, target_margin_);
  pnh_.param("target_max_offset", target_max_offset_, target_max_offset_);
  if (!(target_margin_ >= 0 && target_margin_ < 0.1) || !(target_max_offset_ > 0)) {
    ROS_ERROR("pick_executive: ~target_margin must be in [0, 0.1) m and ~target_max_offset > 0 m; using 0.015 and 0.2");
    target_margin_ = 0.015;
    target_max_offset_ = 0.2;
  }
  // Multi-view (issue 8): the map of a pickup's views and the hand filter applied to every view.
  pnh_.param("multi_view_arc", view_arc_, view_arc_);
  pnh_.param("multi_view_head", view_head_, view_head_);
  pnh_.param("multi_view_resolution", view_resolution_, view_resolution_);
  pnh_.param("multi_view_gripper_range", view_gripper_range_, view_gripper_range_);
  pnh_.param("multi_view_head_range", view_head_range_, view_head_range_);
  pnh_.param("multi_view_half_size", view_half_size_, view_half_size_);
  pnh_.param("multi_view_height", view_height_, view_height_);
  pnh_.param("hand_frame", hand_frame_, std::string("r_gripper_palm_link"));
  pnh_.param("hand_padding", hand_padding_, hand_padding_);
  grasp_adjust::FusionParams fp;
  fp.resolution = view_resolution_;
  if (!std::isfinite(view_arc_) || std::abs(view_arc_) > M_PI || !fp.validate().empty() || !(view_gripper_range_ > 0) ||
      !(view_head_range_ > 0) || !(view_half_size_ > 0) || !(view_height_ > 0) || !(hand_padding_ >= 0)) {
    ROS_ERROR(
        "pick_executive: ~multi_view_arc must be within [-pi, pi], ~multi_view_resolution within (0.5 mm, 1 m), the "
        "ranges, ~multi_view_half_size and ~multi_view_height positive, ~hand_padding >= 0; multi-view parameters "
        "back to their defaults");
    view_arc_ = 0.6;
    view_resolution_ = 0.005;
    view_gripper_range_ = 0.6;
    view_head_range_ = 1.5;
    view_half_size_ = 0.3;
    view_height_ = 0.45;
    hand_padding_ = 0.01;
  }
  std::string hand_model_file;
  pnh_.param("hand_model", hand_model_file, std::string());  // grasp_adjust's YAML box model; empty: its defaults
  if (!hand_model_file.empty()) {
    try {
      hand_model_ = grasp_adjust::GripperModel::fromYamlFile(hand_model_file);
    } catch (const std::exception& e) {
      ROS_ERROR("pick_executive: ~hand_model: %s; using grasp_adjust's default model", e.what());
    }
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
  finger_joints_ = {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"};
  pnh_.param("finger_joints", finger_joints_, finger_joints_);
  const std::string ws_error = workspace_.validate();
  if (!ws_error.empty()) ROS_ERROR("pick_executive: %s: TOP and SIDE goals will be rejected", ws_error.c_str());

  joint_sub_ = nh_.subscribe("joint_states", 10, &PickExecutive::onJointStates, this);
  pressure_sub_ = nh_.subscribe("pressure", 50, &PickExecutive::onPressure, this);
  server_ = std::make_unique<actionlib::SimpleActionServer<PickupAction>>(
      nh_, "pickup", [this](const PickupGoalConstPtr& goal) { execute(goal); }, false);
  server_->start();
  clear_server_ = std::make_unique<actionlib::SimpleActionServer<ClearTableAction>>(
      nh_, "clear_table", [this](const ClearTableGoalConstPtr& goal) { executeClear(goal); }, false);
  clear_server_->start();
  // resolveName, not ros::names::resolve(ns, "literal"): that overload set takes a literal as its bool argument.
  ROS_INFO("pick_executive: serving %s and %s (pregrasps in '%s', table at %.3f m)", nh_.resolveName("pickup").c_str(),
           nh_.resolveName("clear_table").c_str(), frame_.c_str(), workspace_.table_height);
}

PickExecutive::~PickExecutive() {
  if (server_) server_->shutdown();
  if (clear_server_) clear_server_->shutdown();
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

bool PickExecutive::preemptRequested() const {
  if (!ros::ok()) return true;
  return clearing_ ? clear_server_->isPreemptRequested() : server_->isPreemptRequested();
}

void PickExecutive::startPhase(Phase phase) {
  phase_ = phase;
  phase_start_ = ros::Time::now();
  PickupFeedback fb;
  fb.phase = static_cast<uint8_t>(phase);
  fb.phase_name = phaseName(phase);
  if (clearing_) {
    clear_feedback_.pickup = fb;
    clear_feedback_.attempt_done = false;
    clear_server_->publishFeedback(clear_feedback_);
  } else {
    server_->publishFeedback(fb);
  }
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
  if (!out->final_pose.header.frame_id.empty()) last_pose_ = out->final_pose;
  return {};
}

PickExecutive::Status PickExecutive::moveReached(const geometry_msgs::PoseStamped& target, bool guarded,
                                                 const std::string& what, bool loaded) {
  reactive_tactile::MoveGripperResult m;
  Status s = move(target, guarded, what, &m);
  if (s.ok() && loaded && m.outcome == reactive_tactile::MoveGripperResult::BLOCKED &&
      arrivedLoaded(m.final_pose, target))
    return s;
  if (s.ok() && m.outcome != reactive_tactile::MoveGripperResult::REACHED)
    s = {PickupResult::MOTION_BLOCKED, what + ": " + moveOutcomeName(m.outcome) + ": " + m.message};
  return s;
}

bool PickExecutive::arrivedLoaded(const geometry_msgs::PoseStamped& final, const geometry_msgs::PoseStamped& target) {
  if (final.header.frame_id.empty()) return false;
  try {
    const Eigen::Isometry3d target_from_final = tf2::transformToEigen(
        tf_buffer_->lookupTransform(target.header.frame_id, final.header.frame_id, ros::Time(0), ros::Duration(0.5)));
    const bool close = closeTo(target_from_final * fromMsg(final.pose), fromMsg(target.pose),
                               loaded_position_tolerance_, loaded_angle_tolerance_);
    if (close) ROS_DEBUG("pick_executive: blocked within the loaded tolerance of the target: arrived");
    return close;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "pick_executive: cannot compare the final pose with the target: %s", e.what());
    return false;
  }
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

PickExecutive::Status PickExecutive::waitCloud(const std::string& topic, const ros::Time& after,
                                               sensor_msgs::PointCloud2ConstPtr* cloud) {
  auto latest = std::make_shared<sensor_msgs::PointCloud2ConstPtr>();
  auto arrival = std::make_shared<ros::WallTime>();
  auto guard = std::make_shared<std::mutex>();
  // The stereo chain's messages stamped like its clouds, for the frame-to-grasp latency and its stages: when each
  // camera frame (the left image of each raw pair, on `image`), rectified left image and disparity arrived. In a
  // shared manager this is one more pointer to messages the chain already takes.
  using Arrivals = std::deque<std::pair<ros::Time, ros::WallTime>>;
  auto stages = std::make_shared<std::array<Arrivals, kStages>>();
  const auto note = [stages, guard](Stage stage, const ros::Time& stamp) {
    std::lock_guard<std::mutex> lock(*guard);
    Arrivals& a = (*stages)[stage];
    a.emplace_back(stamp, ros::WallTime::now());
    if (a.size() > 16) a.pop_front();
  };
  std::vector<ros::Subscriber> stage_subs;
  if (topic == "cloud") {
    stage_subs.push_back(nh_.subscribe<sensor_msgs::Image>(
        "image", 4, [note](const sensor_msgs::ImageConstPtr& m) { note(kFrame, m->header.stamp); }));
    stage_subs.push_back(nh_.subscribe<sensor_msgs::Image>(
        "image_rect", 4, [note](const sensor_msgs::ImageConstPtr& m) { note(kRectified, m->header.stamp); }));
    stage_subs.push_back(nh_.subscribe<stereo_msgs::DisparityImage>(
        "disparity", 4, [note](const stereo_msgs::DisparityImageConstPtr& m) { note(kDisparity, m->header.stamp); }));
  }
  // Subscribed only while needed: with nothing listening the stereo chain renders and computes nothing.
  ros::Subscriber sub = nh_.subscribe<sensor_msgs::PointCloud2>(
      topic, 1, [latest, arrival, guard](const sensor_msgs::PointCloud2ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(*guard);
        *latest = msg;
        *arrival = ros::WallTime::now();
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(cloud_timeout_);
  while (true) {
    {
      std::lock_guard<std::mutex> lock(*guard);
      if (*latest && (*latest)->header.stamp > after) {
        *cloud = *latest;
        cloud_arrival_ = *arrival;
        for (int k = 0; k < kStages; ++k) {
          stage_arrival_[k] = ros::WallTime();
          for (const auto& f : (*stages)[k]) {
            if (f.first == (*latest)->header.stamp) stage_arrival_[k] = f.second;
          }
        }
        return {};
      }
    }
    if (preemptRequested()) return {PickupResult::PREEMPTED, "preempted while waiting for a cloud"};
    if (ros::WallTime::now() > deadline) {
      return {PickupResult::NOTHING_SEEN, "no cloud on '" + sub.getTopic() + "' stamped after the move within " +
                                              std::to_string(cloud_timeout_) + " s (wall)"};
    }
    ROS_WARN_THROTTLE(5.0, "pick_executive: waiting for a cloud on %s", sub.getTopic().c_str());
    ros::WallDuration(kPoll).sleep();
  }
}

PickExecutive::Status PickExecutive::sense(const ros::Time& after, sensor_msgs::PointCloud2ConstPtr* cloud) {
  baseline_after_ = after;  // the hand stays here until the grasp: its pads' baseline is taken then (padBaselines)
  const Status s = waitCloud("cloud", after, cloud);
  if (s.ok()) topic_cloud_ = *cloud;  // the gripper camera's cloud as it came: adjust() may name it by its stamp
  return s;
}

PickExecutive::Status PickExecutive::padBaselines() {
  if (!hold_.require_pads) return {};
  // Pad baselines of the free hand, for the verdict after the lift: samples since the last look, which the hand took
  // where it still is. Taken here, not at the look, so that waiting for them adds nothing to the frame-to-grasp time.
  const ros::WallTime pad_deadline = ros::WallTime::now() + ros::WallDuration(state_timeout_);
  while (true) {
    std::vector<std::vector<int16_t>> l, r;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& p : pressure_) {
        if (p->header.stamp <= baseline_after_) continue;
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
  if (have_target_) {
    // The region is in frame_, and the goal's region is read in the intended pose's frame.
    Eigen::Isometry3d pose;
    const Status s = inFrame(intended, PickupResult::NO_VIABLE_GRASP, "intended grasp", &pose);
    if (!s.ok()) return s;
    goal.intended_pose = toMsg(pose, frame_);
    goal.has_target_region = true;
    goal.target_min = tf2::toMsg(Eigen::Vector3d(target_region_.min()));
    goal.target_max = tf2::toMsg(Eigen::Vector3d(target_region_.max()));
  }
  goal.mode = mode;
  // The fresh cloud is named in the goal: the server's own latest cloud might still be the one from before the move.
  // A cloud as it came on our topic goes by its stamp (the server subscribes the same topic in the pipelines: no copy
  // of its megabytes); one we built (a fused map's) goes whole.
  const bool by_stamp = share_clouds_ && cloud == topic_cloud_;
  if (by_stamp)
    goal.cloud_stamp = cloud->header.stamp;
  else
    goal.cloud = *cloud;
  goal.has_table = true;
  goal.table_height = workspace_.table_height;
  goal.max_results = 5;
  const bool global = mode == grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH;
  const std::string what = global ? "GLOBAL_SEARCH" : "LOCAL_SEARCH";
  // A side pickup's searches keep the grasp within side_max_turn of the pregrasp's heading (turnYawWindow), whatever
  // else bounds them.
  const bool in_frame = intended.header.frame_id == frame_;
  const Eigen::Isometry3d intended_pose = fromMsg(intended.pose);
  const bool turn_bound = in_frame && std::isfinite(pickup_heading_) && side_max_turn_ < M_PI;
  const auto turn =
      turn_bound ? turnYawWindow(intended_pose, pickup_heading_, side_max_turn_) : std::make_pair(-M_PI, M_PI);
  // An elongated or box-like target is squeezed across its narrow side (squeezeYawWindow): the search stays within
  // a half angle of it, narrowest first: the squarest grasps (where the outline's axis can be trusted with them),
  // then the friction cone's; unbounded (within the turn bound) only when no window holds a viable grasp (the grasp
  // found then may still hold).
  std::vector<double> angles;
  if (have_squeeze_axis_ && in_frame) {
    if (squeeze_first_ && auto_squeeze_first_angle_ < auto_squeeze_max_angle_ - 1e-9)
      angles.push_back(auto_squeeze_first_angle_);
    angles.push_back(auto_squeeze_max_angle_);
  }
  using AR = grasp_adjust::AdjustGraspResult;
  grasp_adjust::AdjustGraspResultConstPtr r;
  Status s;
  const size_t first = global || angles.empty() ? 0 : std::min(squeeze_stage_, angles.size() - 1);
  for (size_t stage = first; stage <= angles.size(); ++stage) {
    goal.limit_yaw = turn_bound;
    goal.min_yaw = turn.first;
    goal.max_yaw = turn.second;
    if (stage < angles.size()) {
      const auto squeeze = squeezeYawWindow(intended_pose, squeeze_axis_, angles[stage]);
      // Both bounds where they overlap; where they do not, the turn's alone (a squeeze the turn forbids cannot be
      // had).
      if (std::max(squeeze.first, turn.first) > std::min(squeeze.second, turn.second)) continue;
      goal.limit_yaw = true;
      goal.min_yaw = std::max(squeeze.first, turn.first);
      goal.max_yaw = std::min(squeeze.second, turn.second);
    }
    adjust_sent_ = ros::WallTime::now();
    adjust_client_->sendGoal(goal);
    s = waitDone(*adjust_client_, "adjust_grasp " + what, adjust_timeout_, PickupResult::NO_VIABLE_GRASP);
    if (!s.ok()) return s;
    r = adjust_client_->getResult();
    if (global) squeeze_stage_ = stage;
    if (stage == angles.size() || r->error_code != AR::NO_VIABLE_GRASP) break;
    const std::string next = stage + 1 < angles.size()
                                 ? "within " + std::to_string(std::lround(angles[stage + 1] * 180.0 / M_PI)) + " deg"
                             : turn_bound ? "within the side pickup's turn"
                                          : "unbounded";
    ROS_INFO("pick_executive: %s: no viable grasp within %.0f deg of the object's narrow axis (%s); searching %s",
             what.c_str(), angles[stage] * 180.0 / M_PI, r->error_message.c_str(), next.c_str());
  }
  if (by_stamp && r->error_code == grasp_adjust::AdjustGraspResult::NO_CLOUD) {
    ROS_WARN("pick_executive: adjust_grasp does not receive our cloud topic (%s); sending whole clouds from now on",
             r->error_message.c_str());
    share_clouds_ = false;
    return adjust(mode, intended, cloud, best);
  }
  const std::string msg = "adjust_grasp " + what + ": code " + std::to_string(r->error_code) + ": " + r->error_message;
  switch (r->error_code) {
    case AR::SUCCESS:
      if (r->grasps.empty()) return {PickupResult::NO_VIABLE_GRASP, "adjust_grasp " + what + ": no grasps returned"};
      *best = r->grasps.front();
      adjust_search_ = r->search_time;
      adjust_prepare_ = r->prepare_time;
      ROS_INFO("pick_executive: %s: %zu grasps, best cost %.3f, opening %.3f m, %.1f ms (%.1f ms preparing)",
               what.c_str(), r->grasps.size(), best->cost, best->gripper_opening, r->search_time * 1e3,
               r->prepare_time * 1e3);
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
  if (!r->final_pose.header.frame_id.empty()) last_pose_ = r->final_pose;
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

PickExecutive::Status PickExecutive::verdict(const ros::Time& after, const std::string& when, bool pads) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(state_timeout_);
  HoldParams params = hold_;
  params.require_pads = hold_.require_pads && pads;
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
    if (gap_fresh && (pressure_fresh || !params.require_pads)) break;
    if (preemptRequested()) return {PickupResult::PREEMPTED, "preempted during the verdict"};
    if (ros::WallTime::now() > deadline) {
      return {gap_fresh ? PickupResult::TACTILE_FAILURE : PickupResult::MOTION_BLOCKED,
              std::string(gap_fresh ? "no pressure sample " : "no joint_states of the fingers ") + when};
    }
    ros::WallDuration(kPoll).sleep();
  }
  const HoldVerdict v = judgeHold(ev, params);
  ROS_INFO("pick_executive: verdict %s: %s%s", when.c_str(), v.reason.c_str(),
           v.held && !params.require_pads && ev.pads_known && !(ev.left_pad && ev.right_pad)
               ? " (a pad no longer touches: held off the pads)"
               : "");
  if (!v.held) return {PickupResult::DROPPED_AFTER_LIFT, when + ": " + v.reason};
  return {};
}

void PickExecutive::execute(const PickupGoalConstPtr& goal) {
  std::lock_guard<std::mutex> busy(run_mutex_);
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

PickExecutive::Status PickExecutive::pregraspOf(const PickupGoal& goal, geometry_msgs::PoseStamped* pregrasp) {
  have_squeeze_axis_ = false;  // set by an AUTO pregrasp, or by an aimed TOP or SIDE one (aimTarget)
  squeeze_stage_ = 0;          // set by this pickup's global search, if it has one
  pickup_heading_ = std::numeric_limits<double>::quiet_NaN();
  const Status s = pregraspPose(goal, pregrasp);
  if (!s.ok()) return s;
  // The heading a side pickup's grasps keep near (side_max_turn), in our frame.
  Eigen::Isometry3d pose;
  if (inFrame(*pregrasp, PickupResult::INVALID_GOAL, "pregrasp", &pose).ok() && !isTopGrasp(pose)) {
    const Eigen::Vector3d gx = pose.linear().col(0);
    pickup_heading_ = std::atan2(gx.y(), gx.x());
  }
  return s;
}

PickExecutive::Status PickExecutive::pregraspPose(const PickupGoal& goal, geometry_msgs::PoseStamped* pregrasp) {
  if (goal.pregrasp == PickupGoal::TOP || goal.pregrasp == PickupGoal::SIDE) {
    const std::string e = workspace_.validate();
    if (!e.empty()) return {PickupResult::INVALID_GOAL, e};
    *pregrasp = toMsg(goal.pregrasp == PickupGoal::TOP ? topPregrasp(workspace_) : sidePregrasp(workspace_), frame_);
    return {};
  }
  if (goal.pregrasp == PickupGoal::GIVEN) {
    const auto& p = goal.given_pregrasp.pose;
    const std::string e = validatePose(Eigen::Vector3d(p.position.x, p.position.y, p.position.z), quaternionOf(p));
    if (!e.empty()) return {PickupResult::INVALID_GOAL, "given_pregrasp: " + e};
    if (goal.given_pregrasp.header.frame_id.empty())
      return {PickupResult::INVALID_GOAL, "given_pregrasp: empty frame_id"};
    *pregrasp = goal.given_pregrasp;
    return {};
  }
  if (goal.pregrasp == PickupGoal::AUTO) return autoPregrasp(pregrasp);
  return {PickupResult::INVALID_GOAL,
          "unknown pregrasp " + std::to_string(goal.pregrasp) + " (TOP 0, SIDE 1, GIVEN 2, AUTO 3)"};
}

PickExecutive::Status PickExecutive::autoPregrasp(geometry_msgs::PoseStamped* pregrasp) {
  const std::string e = workspace_.validate();
  if (!e.empty()) return {PickupResult::INVALID_GOAL, e};
  have_auto_target_ = false;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<TabletopCluster> clusters;
  const Status s = headClusters(&clusters, &cloud);
  if (!s.ok()) return s;
  // What the hand may meet on its way down to a pregrasp: the objects (the heights segmentTabletop takes).
  pcl::PointCloud<pcl::PointXYZ> obstacles;
  for (const auto& p : cloud) {
    const double h = p.z - workspace_.table_height;
    if (h >= tabletop_.min_height && h <= tabletop_.max_height) obstacles.push_back(p);
  }
  const std::vector<grasp_adjust::Box> hand{hand_model_.box(grasp_adjust::BoxId::kPalm),
                                            hand_model_.box(grasp_adjust::BoxId::kLeftFinger),
                                            hand_model_.box(grasp_adjust::BoxId::kRightFinger)};
  for (const TabletopCluster& c : clusters) {
    const auto failed =
        std::find_if(auto_failures_.begin(), auto_failures_.end(), [&](const std::pair<Eigen::Vector3d, int>& f) {
          return (f.first.head<2>() - c.centroid.head<2>()).norm() < 0.04 && f.second >= auto_give_up_;
        });
    if (failed != auto_failures_.end()) continue;
    const ClearPregrasp clear =
        clearPregraspAbove(c, obstacles, workspace_, backoff_, auto_depth_, hand, auto_clearance_,
                           hand_model_.maxOpening(), static_cast<size_t>(auto_clearance_points_));
    if (clear.turn != 0.0 || clear.blocking > static_cast<size_t>(auto_clearance_points_)) {
      ROS_INFO("pick_executive: AUTO: %zu head-cloud points in the hand's way down; turned %.0f deg: %zu",
               clear.blocking_first, clear.turn * 180.0 / M_PI, clear.blocking);
    }
    *pregrasp = toMsg(clear.pose, frame_);
    pregrasp->header.stamp = ros::Time::now();
    auto_target_ = c.centroid;
    auto_cluster_ = c;
    have_auto_target_ = true;
    // A cluster wider than the opening (beyond the head stereo's widening) is not squeezed across as a whole (two
    // objects merged, or one too wide): its narrow axis says nothing of the part a grasp can hold.
    if (squeezable(c)) squeezeAlong(c, clear.pose.linear().col(1));
    ROS_INFO(
        "pick_executive: AUTO: %zu objects on the table; aiming at (%.3f, %.3f, top %.3f), %zu points, %.3f m wide, "
        "%.3f m long, %.0f %% filled%s",
        clusters.size(), c.centroid.x(), c.centroid.y(), c.max.z(), c.points, c.width, c.length, 100.0 * c.fill,
        have_squeeze_axis_ ? ": squeezed across" : "");
    return {};
  }
  return {PickupResult::NOTHING_SEEN, "head cloud: " + std::to_string(cloud.size()) + " points, " +
                                          std::to_string(clusters.size()) + " objects on the table" +
                                          (clusters.empty() ? "" : ", all given up after failed pickups")};
}

bool PickExecutive::squeezable(const TabletopCluster& c) const {
  return squeezeAcross(c, auto_squeeze_elongation_, auto_squeeze_fill_,
                       hand_model_.maxOpening() + auto_squeeze_width_slack_);
}

void PickExecutive::squeezeAlong(const TabletopCluster& c, const Eigen::Vector3d& axis) {
  have_squeeze_axis_ = true;
  squeeze_first_ = c.fill >= auto_squeeze_fill_;
  squeeze_axis_ = axis;
}

PickExecutive::Status PickExecutive::headClusters(std::vector<TabletopCluster>* clusters,
                                                  pcl::PointCloud<pcl::PointXYZ>* cloud) {
  sensor_msgs::PointCloud2ConstPtr msg;
  const Status s = waitCloud("head_cloud", ros::Time::now(), &msg);
  if (!s.ok()) return s;
  Eigen::Isometry3f frame_from_sensor;
  try {
    frame_from_sensor = tf2::transformToEigen(tf_buffer_->lookupTransform(frame_, msg->header.frame_id,
                                                                          msg->header.stamp, ros::Duration(1.0)))
                            .cast<float>();
  } catch (const tf2::TransformException& ex) {
    return {PickupResult::NOTHING_SEEN, std::string("head cloud: no transform to ") + frame_ + ": " + ex.what()};
  }
  pcl::PointCloud<pcl::PointXYZ> sensor;  // a copy: the message is shared
  pcl::fromROSMsg(*msg, sensor);
  // The hand is in the head's view: at carry height its fingertips hang 31 cm above the table, within the objects'
  // heights, and were taken for an object (a 2 cm wide cluster of 40-60 points, aimed at in vain). Its own points go
  // before the segmentation (and before AUTO's check of the hand's way down), in the camera's frame: the filter also
  // drops the points behind the hand, seen from the cloud's origin.
  try {
    const Eigen::Isometry3f hand_from_sensor =
        tf2::transformToEigen(
            tf_buffer_->lookupTransform(hand_frame_, msg->header.frame_id, msg->header.stamp, ros::Duration(1.0)))
            .cast<float>();
    grasp_adjust::removeHandPoints(sensor, hand_model_, hand_from_sensor, static_cast<float>(hand_padding_));
  } catch (const tf2::TransformException& ex) {
    ROS_WARN_THROTTLE(5.0, "pick_executive: hand not removed from the head cloud (%s)", ex.what());
  }
  pcl::transformPointCloud(sensor, *cloud, frame_from_sensor);
  cloud->header.frame_id = frame_;
  *clusters = segmentTabletop(*cloud, workspace_, tabletop_);
  return {};
}

PickExecutive::Status PickExecutive::aimTarget(const PickupGoal& goal, const geometry_msgs::PoseStamped& pregrasp) {
  have_target_ = false;
  if (goal.target == PickupGoal::ANY_OBJECT) return {};
  if (goal.pregrasp == PickupGoal::AUTO) return targetCluster(auto_cluster_);  // the cluster its pregrasp aimed at
  // TOP and SIDE point at the workspace centre; a given pregrasp at its own grasp's fingertips.
  if (goal.pregrasp == PickupGoal::TOP || goal.pregrasp == PickupGoal::SIDE) {
    TabletopCluster aimed;
    const Status s = targetNear(workspace_.centre, &aimed);
    const bool squeeze = goal.pregrasp == PickupGoal::TOP ? top_squeeze_ : side_squeeze_;
    if (s.ok() && squeeze && squeezable(aimed)) {
      squeezeAlong(aimed, Eigen::Vector3d(aimed.minor_axis.x(), aimed.minor_axis.y(), 0.0));
      ROS_INFO(
          "pick_executive: %s: the aimed object, %.3f m wide, %.3f m long, %.0f %% filled, is squeezed across "
          "(%.2f, %.2f)",
          goal.pregrasp == PickupGoal::TOP ? "TOP" : "SIDE", aimed.width, aimed.length, 100.0 * aimed.fill,
          aimed.minor_axis.x(), aimed.minor_axis.y());
    }
    return s;
  }
  if (goal.pregrasp != PickupGoal::GIVEN) return targetNear(workspace_.centre);
  Eigen::Isometry3d pose;
  const Status s = inFrame(pregrasp, PickupResult::INVALID_GOAL, "AIMED_OBJECT: given_pregrasp", &pose);
  if (!s.ok()) return s;
  return targetNear((backOff(pose, -backoff_) * Eigen::Vector3d(workspace_.fingertip_offset, 0, 0)).head<2>());
}

PickExecutive::Status PickExecutive::inFrame(const geometry_msgs::PoseStamped& pose, int32_t code,
                                             const std::string& what, Eigen::Isometry3d* out) const {
  if (pose.header.frame_id == frame_) {
    *out = fromMsg(pose.pose);
    return {};
  }
  try {  // the frames involved are static (pregrasps, grasps): the latest transform
    *out = tf2::transformToEigen(
               tf_buffer_->lookupTransform(frame_, pose.header.frame_id, ros::Time(0), ros::Duration(1.0))) *
           fromMsg(pose.pose);
    return {};
  } catch (const tf2::TransformException& ex) {
    return {code, what + ": no transform from '" + pose.header.frame_id + "' to " + frame_ + ": " + ex.what()};
  }
}

PickExecutive::Status PickExecutive::targetNear(const Eigen::Vector2d& aim, TabletopCluster* aimed) {
  have_target_ = false;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<TabletopCluster> clusters;
  const Status s = headClusters(&clusters, &cloud);
  if (!s.ok()) return {s.code, "AIMED_OBJECT: " + s.message};
  const int i = aimedCluster(clusters, aim, target_max_offset_);
  if (i < 0) {
    char m[200];
    std::snprintf(m, sizeof(m), "AIMED_OBJECT: the head sees %zu objects, none within %.2f m of the aim (%.3f, %.3f)",
                  clusters.size(), target_max_offset_, aim.x(), aim.y());
    return {PickupResult::NOTHING_SEEN, m};
  }
  if (aimed) *aimed = clusters[i];
  return targetCluster(clusters[i]);
}

PickExecutive::Status PickExecutive::targetCluster(const TabletopCluster& target) {
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(target_margin_);
  target_region_ = Eigen::AlignedBox3d(target.min - grow, target.max + grow);
  have_target_ = true;
  ROS_INFO(
      "pick_executive: AIMED_OBJECT: the grasp point stays within (%.3f, %.3f, %.3f)-(%.3f, %.3f, %.3f), the "
      "bounds of the head's %zu-point object at (%.3f, %.3f) grown by %.3f m",
      target_region_.min().x(), target_region_.min().y(), target_region_.min().z(), target_region_.max().x(),
      target_region_.max().y(), target_region_.max().z(), target.points, target.centroid.x(), target.centroid.y(),
      target_margin_);
  return {};
}

PickExecutive::Status PickExecutive::lookAround(const geometry_msgs::PoseStamped& pregrasp_msg, int count,
                                                sensor_msgs::PointCloud2ConstPtr* fused) {
  Eigen::Isometry3d pose;  // GIVEN may be in any frame; the map and the views are in frame_
  const Status framed = inFrame(pregrasp_msg, PickupResult::INVALID_GOAL, "multi-view: pregrasp", &pose);
  if (!framed.ok()) return framed;
  // The views swing about the point the pregrasp looks at: its grasp's fingertips.
  const Eigen::Vector3d target = backOff(pose, -(backoff_ + workspace_.fingertip_offset)).translation();
  grasp_adjust::FusionParams fp;
  fp.resolution = view_resolution_;
  fp.workspace_min =
      Eigen::Vector3d(target.x() - view_half_size_, target.y() - view_half_size_, workspace_.table_height - 0.02);
  fp.workspace_max = Eigen::Vector3d(target.x() + view_half_size_, target.y() + view_half_size_,
                                     workspace_.table_height + view_height_);
  fusion_ = std::make_unique<grasp_adjust::CloudFusion>(fp);
  if (view_head_) {
    sensor_msgs::PointCloud2ConstPtr head;
    Status s = waitCloud("head_cloud", ros::Time::now(), &head);
    if (s.ok()) s = addToMap(head, view_head_range_);
    if (s.code == PickupResult::PREEMPTED) return s;
    if (!s.ok()) ROS_WARN("pick_executive: multi-view without the head: %s", s.message.c_str());
  }
  const std::vector<Eigen::Isometry3d> views = viewArc(pose, target, workspace_.robot, count, view_arc_);
  sensor_msgs::PointCloud2ConstPtr cloud;
  int seen = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    const std::string what = "move to view " + std::to_string(k + 1) + " of " + std::to_string(views.size());
    Status s = moveReached(toMsg(views[k], frame_), true, what);
    const bool last = k + 1 == views.size();  // the pregrasp: the pipeline goes on from there
    if (!s.ok() && (last || s.code == PickupResult::PREEMPTED)) return s;
    if (!s.ok()) {
      ROS_WARN("pick_executive: multi-view: %s; view skipped", s.message.c_str());
      continue;
    }
    s = sense(ros::Time::now(), &cloud);
    if (s.ok()) s = addToMap(cloud, view_gripper_range_);
    if (!s.ok()) return s;
    ++seen;
  }
  const Status s = mapCloud(cloud->header.stamp, fused);
  // The count from the map's cloud: listing the occupied voxels walks the whole tree, once is enough.
  ROS_INFO("pick_executive: multi-view: %d gripper views%s fused, %u occupied voxels", seen,
           view_head_ ? " and the head's" : "", s.ok() ? (*fused)->width * (*fused)->height : 0u);
  return s;
}

PickExecutive::Status PickExecutive::addToMap(const sensor_msgs::PointCloud2ConstPtr& msg, double max_range) {
  if (!fusion_) return {PickupResult::NOTHING_SEEN, "multi-view: no map"};
  Eigen::Isometry3f map_from_sensor, hand_from_sensor;
  try {
    map_from_sensor = tf2::transformToEigen(tf_buffer_->lookupTransform(frame_, msg->header.frame_id, msg->header.stamp,
                                                                        ros::Duration(1.0)))
                          .cast<float>();
    hand_from_sensor = tf2::transformToEigen(tf_buffer_->lookupTransform(hand_frame_, msg->header.frame_id,
                                                                         msg->header.stamp, ros::Duration(1.0)))
                           .cast<float>();
  } catch (const tf2::TransformException& e) {
    return {PickupResult::NOTHING_SEEN, "multi-view: cloud from " + msg->header.frame_id + " not added: " + e.what()};
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromROSMsg(*msg, cloud);
  // The hand's own fingers in a view (or the hand in the head's view) are left out.
  const std::vector<Eigen::Vector3f> points = grasp_adjust::mapPoints(
      cloud, map_from_sensor, &hand_model_, hand_from_sensor, static_cast<float>(hand_padding_));
  const grasp_adjust::InsertStats st = fusion_->insert(points, map_from_sensor.translation(), max_range);
  ROS_DEBUG("pick_executive: multi-view: %zu of %zu points from %s in the map", st.points_used, st.points_in,
            msg->header.frame_id.c_str());
  return {};
}

PickExecutive::Status PickExecutive::mapCloud(const ros::Time& stamp, sensor_msgs::PointCloud2ConstPtr* out) const {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3f& c : fusion_->occupiedCentres()) cloud.push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
  if (cloud.empty()) return {PickupResult::NOTHING_SEEN, "multi-view: the fused map holds no occupied voxel"};
  sensor_msgs::PointCloud2Ptr msg(new sensor_msgs::PointCloud2);
  pcl::toROSMsg(cloud, *msg);
  msg->header.frame_id = frame_;
  msg->header.stamp = stamp;
  *out = msg;
  return {};
}

PickExecutive::Status PickExecutive::run(const PickupGoal& goal, PickupResult* result) {
  // --- Goal checks: nothing moves for an invalid goal.
  const double lift = goal.lift_height == 0.0 ? 0.1 : goal.lift_height;
  if (!std::isfinite(lift) || lift < 0 || lift > max_lift_)
    return {PickupResult::INVALID_GOAL,
            "lift_height " + std::to_string(goal.lift_height) + " outside [0, " + std::to_string(max_lift_) + "] m"};
  if (goal.target > PickupGoal::AIMED_OBJECT)
    return {PickupResult::INVALID_GOAL,
            "unknown target " + std::to_string(goal.target) + " (ANY_OBJECT 0, AIMED_OBJECT 1)"};
  geometry_msgs::PoseStamped pregrasp;
  Status s = pregraspOf(goal, &pregrasp);
  if (s.ok()) s = aimTarget(goal, pregrasp);  // kept for the regrasps: the hand may hide the object from the head then
  if (!s.ok()) return s;
  s = ensureClients(goal.use_reactive);
  if (!s.ok()) return s;
  std::string missed_first;  // the first pass's miss, named in a failed regrasp's message
  for (int regrasp = 0;; ++regrasp) {
    s = attempt(goal, pregrasp, lift, result);
    if (!s.ok() && regrasp > 0)
      s.message += " (in regrasp " + std::to_string(regrasp) + ", after: " + missed_first + ")";
    // A physical miss (closed on nothing, or lost on the lift) leaves the object near where the grasp aimed, and the
    // hand has learnt nothing a new look would not show: look again from the missed grasp's own pregrasp. Anything
    // else (nothing seen, no viable grasp, blocked, preempted) would fail the same way again.
    const bool missed = (s.code == PickupResult::TACTILE_FAILURE && !result->phase_names.empty() &&
                         result->phase_names.back() == "GRASP") ||
                        s.code == PickupResult::DROPPED_AFTER_LIFT;
    if (!missed || regrasp >= regrasps_ || result->chosen_grasp.header.frame_id.empty()) return s;
    ROS_WARN("pick_executive: %s; regrasp %d of %d from the missed grasp's pregrasp", s.message.c_str(), regrasp + 1,
             regrasps_);
    if (regrasp == 0) missed_first = s.message;
    pregrasp = toMsg(backOff(fromMsg(result->chosen_grasp.pose), backoff_), result->chosen_grasp.header.frame_id);
    if (have_target_) {
      // The miss may have pushed the object out of its region: the head looks again (the hand's own points are left
      // out of the head cloud), for the object nearest the middle of the old region. Not the object nearest the
      // missed grasp: that may be the neighbour the miss was beside (measured: a CI run lifted the soup can in the
      // aimed side test, and 1 of 30 obstacle trials did); a miss moves the object a few cm, less than that.
      const Status t = targetNear(target_region_.center().head<2>());
      if (!t.ok())
        return {t.code,
                t.message + " (before regrasp " + std::to_string(regrasp + 1) + ", after: " + missed_first + ")"};
    }
  }
}

PickExecutive::Status PickExecutive::attempt(const PickupGoal& goal, const geometry_msgs::PoseStamped& pregrasp,
                                             double lift, PickupResult* result) {
  result->chosen_grasp = geometry_msgs::PoseStamped();  // a regrasp's result names its own grasp or none
  // --- Pregrasp: open wide (the camera sees between the fingers, and the pad baselines need free pads).
  startPhase(Phase::kMoveToPregrasp);
  reactive_tactile::GripperCommandResult g;
  Status s = commandGripper(max_gap_, max_contact_force_, &g);
  if (s.ok()) s = approachPregrasp(pregrasp);
  if (s.ok()) s = moveReached(pregrasp, true, "move to the pregrasp");
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kSense);
  sensor_msgs::PointCloud2ConstPtr cloud;
  const bool multi_view = goal.views > 1;
  fusion_.reset();
  s = multi_view ? lookAround(pregrasp, goal.views, &cloud) : sense(ros::Time::now(), &cloud);
  endPhase(result);
  if (!s.ok()) return s;

  // The grasp a pregrasp stands for: backoff ahead along Gx (the searches start there, at the object's height).
  grasp_adjust::GraspCandidate chosen;
  chosen.pose = toMsg(backOff(fromMsg(pregrasp.pose), -backoff_), pregrasp.header.frame_id);
  // GLOBAL_SEARCH on the cloud in hand, then the move to the new pregrasp and a fresh look from there.
  const auto replan = [&]() -> Status {
    startPhase(Phase::kGlobalSearch);
    Status r = adjust(grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH, chosen.pose, cloud, &chosen);
    endPhase(result);
    if (!r.ok()) return r;

    startPhase(Phase::kMoveToNewPregrasp);
    r = moveToNewPregrasp(toMsg(backOff(fromMsg(chosen.pose.pose), backoff_), chosen.pose.header.frame_id));
    endPhase(result);
    if (!r.ok()) return r;

    startPhase(Phase::kSense);
    r = sense(ros::Time::now(), &cloud);
    // Multi-view: the new pregrasp's view joins the map, and the local search plans on the map.
    if (r.ok() && multi_view) r = addToMap(cloud, view_gripper_range_);
    if (r.ok() && multi_view) r = mapCloud(cloud->header.stamp, &cloud);
    endPhase(result);
    return r;
  };
  if (goal.use_global) {
    s = replan();
    if (!s.ok()) return s;
  }

  for (int replans = 0; !goal.skip_local; ++replans) {
    startPhase(Phase::kLocalSearch);
    s = adjust(grasp_adjust::AdjustGraspGoal::LOCAL_SEARCH, chosen.pose, cloud, &chosen);
    endPhase(result);
    if (s.ok()) {
      // The frame-to-grasp latency (issue target 50 ms): from the fresh cloud's arrival here to the local grasp in
      // hand, and before it the stereo chain's part, from the arrival of the camera frame the cloud was made of.
      const ros::WallTime now = ros::WallTime::now();
      ROS_INFO(
          "pick_executive: cloud to local grasp %.1f ms (wall): %.1f before the goal, %.1f preparing, %.1f searching, "
          "%.1f to the result",
          (now - cloud_arrival_).toSec() * 1e3, (adjust_sent_ - cloud_arrival_).toSec() * 1e3, adjust_prepare_ * 1e3,
          (adjust_search_ - adjust_prepare_) * 1e3, ((now - adjust_sent_).toSec() - adjust_search_) * 1e3);
      const ros::WallTime& frame = stage_arrival_[kFrame];
      if (!frame.isZero()) {
        // The chain's stages, each from the one before it: sync and rectification, matching, the cloud.
        const auto since = [](const ros::WallTime& t, const ros::WallTime& from) {
          if (t.isZero() || from.isZero()) return std::string("?");
          char ms[32];
          std::snprintf(ms, sizeof(ms), "%.1f", (t - from).toSec() * 1e3);
          return std::string(ms);
        };
        ROS_INFO(
            "pick_executive: frame to local grasp %.1f ms (wall): %.1f frame to cloud (the stereo chain: %s to the "
            "rectified image, %s to the disparity, %s to the cloud), %.1f cloud to grasp",
            (now - frame).toSec() * 1e3, (cloud_arrival_ - frame).toSec() * 1e3,
            since(stage_arrival_[kRectified], frame).c_str(),
            since(stage_arrival_[kDisparity], stage_arrival_[kRectified]).c_str(),
            since(cloud_arrival_, stage_arrival_[kDisparity]).c_str(), (now - cloud_arrival_).toSec() * 1e3);
      } else {
        ROS_WARN_THROTTLE(60.0,
                          "pick_executive: no frame stamped like the cloud arrived on '%s': frame-to-grasp "
                          "latency unknown",
                          nh_.resolveName("image").c_str());
      }
      break;
    }
    // The closer look may show the chosen grasp colliding, or the object elsewhere than the first look put it: a
    // global search on this look (ours; the paper stops here) finds the grasp it does allow, looked at once more.
    if (s.code != PickupResult::NO_VIABLE_GRASP || !goal.use_global || replans >= local_replans_) return s;
    ROS_WARN("pick_executive: %s; re-planning with GLOBAL_SEARCH on this look", s.message.c_str());
    const Status r = replan();
    if (!r.ok()) return {r.code, r.message + " (re-planning after: " + s.message + ")"};
  }
  result->chosen_grasp = chosen.pose;
  result->attempted_grasps.push_back(chosen.pose);

  startPhase(Phase::kGrasp);
  geometry_msgs::PoseStamped hand;
  s = padBaselines();
  if (s.ok()) s = goal.use_reactive ? graspReactive(chosen, &hand) : graspPlain(chosen, &hand);
  // The grasp touched gently (its contact force limit); what holds the object from the lift on is the full squeeze.
  // Measured on the paper clutter scenes: at 20 N most objects lost were heavy ones held off their centre of mass
  // (the 1 kg milk carton) creeping down the pads during the transfer to the bin.
  if (s.ok()) {
    reactive_tactile::GripperCommandResult g;
    s = commandGripper(0.0, hold_force_, &g);
    ROS_INFO("pick_executive: holding at %.1f N: gap %.4f m, effort %.1f N%s", hold_force_, g.position, g.effort,
             g.stalled ? ", stalled on the object" : "");
  }
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kLift);
  geometry_msgs::PoseStamped up = hand;  // world or base_footprint: both z up
  up.pose.position.z += lift;
  s = moveReached(up, false, "lift", true);
  const ros::Time lifted = ros::Time::now();
  endPhase(result);
  if (!s.ok()) return s;

  startPhase(Phase::kVerdict);
  s = verdict(lifted, "after the lift");
  endPhase(result);
  return s;
}

// --- clear_table ---------------------------------------------------------------------------------------------

PickExecutive::Status PickExecutive::carry(const geometry_msgs::PoseStamped& target, double speed,
                                           const std::string& what) {
  reactive_tactile::MoveGripperGoal goal;
  goal.target_pose = target;
  goal.target_pose.header.stamp = ros::Time::now();
  goal.speed = speed;
  goal.stop_on_contact = false;  // holding an object: it touches the fingers all the way
  goal.max_contact_force = carry_force_;
  // A held object swinging on a long transfer can make the compliant arm lag past its blocked threshold for a
  // moment, with nothing in the way: one more try from where the hand stopped (measured on the paper clutter scenes:
  // most BIN_FAILED stops were "over the bin: BLOCKED by" the held object itself).
  for (int attempt = 0;; ++attempt) {
    move_client_->sendGoal(goal);
    Status s = waitDone(*move_client_, what, move_timeout_, PickupResult::MOTION_BLOCKED);
    if (!s.ok()) return s;
    const auto r = move_client_->getResult();
    if (!r->final_pose.header.frame_id.empty()) last_pose_ = r->final_pose;
    if (r->outcome == reactive_tactile::MoveGripperResult::REACHED) return {};
    if (r->outcome == reactive_tactile::MoveGripperResult::BLOCKED && arrivedLoaded(r->final_pose, goal.target_pose))
      return {};
    if (r->outcome != reactive_tactile::MoveGripperResult::BLOCKED || attempt >= 1)
      return {PickupResult::MOTION_BLOCKED, what + ": " + moveOutcomeName(r->outcome) + ": " + r->message};
    ROS_WARN("pick_executive: %s: %s; trying once more", what.c_str(), r->message.c_str());
    goal.target_pose.header.stamp = ros::Time::now();
  }
}

PickExecutive::Status PickExecutive::dropIntoBin() {
  if (last_pose_.header.frame_id.empty()) return {PickupResult::MOTION_BLOCKED, "bin: hand pose unknown"};
  const Eigen::Isometry3d hand = fromMsg(last_pose_.pose);
  // The object sits between the fingertips: bring that point over the bin, orientation unchanged.
  const Eigen::Vector3d tip_offset = hand.linear() * Eigen::Vector3d(workspace_.fingertip_offset, 0, 0);
  Eigen::Isometry3d up = hand;
  up.translation().z() = std::max(hand.translation().z(), carry_height_);
  Status s = carry(toMsg(up, last_pose_.header.frame_id), transfer_speed_, "up to carry height");
  if (!s.ok()) return s;
  // Released over a new point of a 3 x 3 grid each time. Measured on paper clutter side_03 (2026-12-18): upright
  // objects released low over one point land standing and the next lands on top; in 4 of 6 runs the tower rose above
  // the rim and its top object stayed there or rolled off onto the floor (0 of 5 runs with the grid).
  const Eigen::Vector2d release = binReleasePoint(bin_position_.head<2>(), bin_spread_, bin_drops_);
  Eigen::Isometry3d over = up;
  over.translation().head<2>() = release - tip_offset.head<2>();
  s = carry(toMsg(over, last_pose_.header.frame_id), transfer_speed_, "over the bin");
  if (!s.ok()) return s;
  // An object that slipped out on the way fell somewhere else (often back on the table): not a drop into the bin.
  // Here, in the air with the squeeze on, only the lifted object can keep the fingers apart, so the gap alone
  // decides; the pads were checked after the lift. Measured on the paper clutter scenes (2026-12-18): 3 of the 6
  // "drops" were objects still between the fingers (gaps 3.9-6.0 cm) that had slid off one pad's cells onto its tip
  // or side, and then fell into the bin when the failed pickup opened the hand there.
  s = verdict(ros::Time::now(), "over the bin", false);
  if (!s.ok()) return s;
  Eigen::Isometry3d low = over;
  low.translation().z() = std::min(over.translation().z(), bin_position_.z() - tip_offset.z());
  if (low.translation().z() < over.translation().z() - 1e-3) {
    s = carry(toMsg(low, last_pose_.header.frame_id), transfer_speed_, "down into the bin");
    // Blocked on the way down means something below the object: the bin's floor or the objects already in it. The
    // hand is over the bin either way, so it lets go there.
    if (s.code == PickupResult::PREEMPTED) return s;
    if (!s.ok()) ROS_WARN("pick_executive: %s; releasing here, over the bin", s.message.c_str());
  }
  reactive_tactile::GripperCommandResult g;
  s = commandGripper(max_gap_, max_contact_force_, &g);
  if (!s.ok()) return s;
  ++bin_drops_;
  return carry(toMsg(over, last_pose_.header.frame_id), transfer_speed_, "up from the bin");
}

PickExecutive::Status PickExecutive::retreat() {
  reactive_tactile::GripperCommandResult g;
  Status s = commandGripper(max_gap_, max_contact_force_, &g);
  if (!s.ok() || last_pose_.header.frame_id.empty()) return s;
  Eigen::Isometry3d up = fromMsg(last_pose_.pose);
  if (up.translation().z() >= carry_height_ - 1e-3) return {};
  up.translation().z() = carry_height_;
  return carry(toMsg(up, last_pose_.header.frame_id), transfer_speed_, "retreat up");
}

PickExecutive::Status PickExecutive::approachPregrasp(const geometry_msgs::PoseStamped& pregrasp) {
  auto guarded = [this](const geometry_msgs::PoseStamped& target, const std::string& what) {
    return moveReached(target, true, what);
  };
  // 1. Straight up to carry height where the hand is (after a grasp, a drop or a failure it may be among objects).
  // Force-limited, not guarded: after a miss the open hand may still touch the object or its neighbour (measured: the
  // tea box's soup can stopped a guarded rise at once), and rising from a touch is what a retreat does.
  if (!last_pose_.header.frame_id.empty() && last_pose_.pose.position.z < carry_height_ - 1e-3) {
    geometry_msgs::PoseStamped up = last_pose_;
    up.pose.position.z = carry_height_;
    Status s = moveReached(up, false, "move up to carry height");
    if (!s.ok()) return s;
  }
  // 2. Over the entry point at carry height, turning to the pregrasp's orientation up there; 3. down to it. The entry
  // point is the pregrasp backed off along its Gx: straight above a top pregrasp, on the robot's side of a side one,
  // so the last move sweeps only the space the camera is about to look into.
  const Eigen::Isometry3d entry = backOff(fromMsg(pregrasp.pose), approach_backoff_);
  Eigen::Isometry3d above = entry;
  above.translation().z() = std::max(entry.translation().z(), carry_height_);
  Status s = guarded(toMsg(above, pregrasp.header.frame_id), "move over the pregrasp's entry point");
  if (!s.ok() || above.translation().z() - entry.translation().z() < 1e-3) return s;
  return guarded(toMsg(entry, pregrasp.header.frame_id), "move down to the pregrasp's entry point");
}

PickExecutive::Status PickExecutive::moveToNewPregrasp(const geometry_msgs::PoseStamped& pregrasp) {
  const geometry_msgs::PoseStamped from = last_pose_;
  reactive_tactile::MoveGripperResult m;
  Status s = move(pregrasp, true, "move to the new pregrasp", &m);
  if (!s.ok() || m.outcome == reactive_tactile::MoveGripperResult::REACHED) return s;
  const Status straight = {PickupResult::MOTION_BLOCKED,
                           "move to the new pregrasp: " + moveOutcomeName(m.outcome) + ": " + m.message};
  // Measured on the tea box behind a soup can (side pregrasp): the search turns the hand past the can to the box's
  // side, and the straight way there meets the can. The way back is the way the hand came, so it is free; from there
  // the hand goes up and comes down to the new pregrasp from its own entry point, over whatever stood between. The
  // way back starts at the contact, so it is not guarded (a guarded move would stop at once), only force-limited.
  if (!detour_blocked_ || m.outcome != reactive_tactile::MoveGripperResult::CONTACT || from.header.frame_id.empty())
    return straight;
  ROS_WARN("pick_executive: %s; going back and around", straight.message.c_str());
  s = moveReached(from, false, "back from the blocked way to the new pregrasp");
  if (s.ok()) s = approachPregrasp(pregrasp);
  if (s.ok()) s = moveReached(pregrasp, true, "move to the new pregrasp around");
  if (!s.ok()) s.message += " (after: " + straight.message + ")";
  return s;
}

void PickExecutive::executeClear(const ClearTableGoalConstPtr& goal) {
  std::lock_guard<std::mutex> busy(run_mutex_);
  clearing_ = true;
  clear_feedback_ = ClearTableFeedback();
  const ros::Time start = ros::Time::now();
  ClearTableResult result;
  clear(*goal, &result);
  result.total_time = (ros::Time::now() - start).toSec();
  clearing_ = false;
  ROS_INFO("pick_executive: clear_table: %s (%d objects dropped in %zu attempts, %.1f s)", result.stop_message.c_str(),
           result.objects_dropped, result.attempts.size(), result.total_time);
  if (result.stop_code == ClearTableResult::PREEMPTED)
    clear_server_->setPreempted(result, result.stop_message);
  else if (result.stop_code == ClearTableResult::INVALID_GOAL || result.stop_code == ClearTableResult::BIN_FAILED)
    clear_server_->setAborted(result, result.stop_message);
  else
    clear_server_->setSucceeded(result, result.stop_message);
}

void PickExecutive::clear(const ClearTableGoal& goal, ClearTableResult* result) {
  const int max_failures =
      goal.max_consecutive_failures > 0 ? goal.max_consecutive_failures : max_consecutive_failures_;
  const int max_attempts = goal.max_attempts > 0 ? goal.max_attempts : max_attempts_;
  PickupGoal pickup;
  pickup.pregrasp = goal.pregrasp;
  pickup.use_global = goal.use_global;
  pickup.use_reactive = goal.use_reactive;
  pickup.skip_local = goal.skip_local;
  pickup.views = goal.views;
  pickup.lift_height = goal.lift_height == 0.0 ? clear_lift_ : goal.lift_height;
  auto stop = [result](int32_t code, const std::string& message) {
    result->stop_code = code;
    result->stop_message = message;
  };
  bool automatic = goal.pregrasp == PickupGoal::AUTO;
  if (goal.pregrasp != PickupGoal::TOP && goal.pregrasp != PickupGoal::SIDE && !automatic)
    return stop(ClearTableResult::INVALID_GOAL,
                "pregrasp must be TOP (0), SIDE (1) or AUTO (3), not " + std::to_string(goal.pregrasp));
  if (goal.max_consecutive_failures < 0 || goal.max_attempts < 0)
    return stop(ClearTableResult::INVALID_GOAL, "max_consecutive_failures and max_attempts must not be negative");
  Status s;
  if (automatic) {
    const std::string e = workspace_.validate();  // the pregrasps come from the head cloud, attempt by attempt
    if (!e.empty()) return stop(ClearTableResult::INVALID_GOAL, e);
  } else {
    geometry_msgs::PoseStamped pregrasp;
    s = pregraspOf(pickup, &pregrasp);
    if (!s.ok()) return stop(ClearTableResult::INVALID_GOAL, s.message);
  }
  auto_failures_.clear();

  int failures = 0;
  for (int attempt = 1; attempt <= max_attempts; ++attempt) {
    clear_feedback_.attempt = attempt;
    PickupResult r;
    // From the bin (or a failed grasp) the way to the pregrasp goes over the objects.
    s = run(pickup, &r);  // its MOVE_TO_PREGRASP comes in from carry height
    r.success = s.ok();
    r.error_code = s.code;
    r.error_message = s.message;
    if (s.code == PickupResult::INVALID_GOAL) return stop(ClearTableResult::INVALID_GOAL, s.message);
    if (s.code == PickupResult::PREEMPTED) {
      result->attempts.push_back(r);
      return stop(ClearTableResult::PREEMPTED, s.message);
    }
    bool dropped = false;
    if (s.ok()) {
      const Status b = dropIntoBin();
      if (b.code == PickupResult::PREEMPTED) {
        result->attempts.push_back(r);
        return stop(ClearTableResult::PREEMPTED, b.message);
      }
      if (b.code == PickupResult::DROPPED_AFTER_LIFT) {
        // Lost on the way: a failed pickup (the next look may find the object again), not a broken bin move.
        reactive_tactile::GripperCommandResult g;
        commandGripper(max_gap_, max_contact_force_, &g);
        s = b;
        r.success = false;
        r.error_code = b.code;
        r.error_message = b.message;
      } else if (!b.ok()) {
        reactive_tactile::GripperCommandResult g;
        commandGripper(max_gap_, max_contact_force_, &g);  // let go where the hand is; best effort
        result->attempts.push_back(r);
        return stop(ClearTableResult::BIN_FAILED, b.message);
      } else {
        dropped = true;
        ++result->objects_dropped;
        failures = 0;
      }
    }
    result->attempts.push_back(r);
    clear_feedback_.objects_dropped = result->objects_dropped;
    clear_feedback_.attempt_done = true;
    clear_feedback_.last = r;
    clear_server_->publishFeedback(clear_feedback_);
    ROS_INFO("pick_executive: clear_table attempt %d: %s", attempt,
             dropped ? "dropped into the bin" : s.message.c_str());
    if (dropped) continue;
    // Nothing (graspable) seen from the pregrasp itself: the table is clear as far as the camera can tell. After a
    // move to a new pregrasp something had been seen, so a failure there is a failed pickup.
    const bool from_pregrasp =
        std::find(r.phase_names.begin(), r.phase_names.end(), "MOVE_TO_NEW_PREGRASP") == r.phase_names.end();
    bool look_only = false;
    if (automatic) {
      // The head still saw an object there: count the failure against it, so that it is given up after
      // ~auto_give_up tries; "cleared" is only the head seeing nothing (left) on the table.
      if (r.phase_names.empty() && s.code == PickupResult::NOTHING_SEEN)
        return stop(ClearTableResult::CLEARED, "nothing left on the table: " + s.message);
      if (have_auto_target_) {
        auto f = std::find_if(auto_failures_.begin(), auto_failures_.end(),
                              [this](const std::pair<Eigen::Vector3d, int>& e) {
                                return (e.first.head<2>() - auto_target_.head<2>()).norm() < 0.04;
                              });
        if (f == auto_failures_.end())
          auto_failures_.emplace_back(auto_target_, 1);
        else
          ++f->second;
      }
    } else if (from_pregrasp && (s.code == PickupResult::NOTHING_SEEN || s.code == PickupResult::NO_VIABLE_GRASP)) {
      // One view from the fixed pregrasp can miss what is left. Seen in a rostest run on clutter_top_3 (2026-12-18):
      // the first object slipped out on the way to the bin and fell back; the next look found 2437 points within reach
      // but no grasp, and the table was called clear with all three objects on it. The head's wider view decides; if it
      // sees objects, the rest of the clearing aims a pregrasp at each of them (as AUTO does). Without a head cloud the
      // fixed view's verdict stands.
      std::vector<TabletopCluster> clusters;
      pcl::PointCloud<pcl::PointXYZ> head;
      const Status h = headClusters(&clusters, &head);
      if (!h.ok() || clusters.empty())
        return stop(ClearTableResult::CLEARED, "nothing graspable seen: " + s.message +
                                                   (h.ok() ? "; the head sees no object on the table either"
                                                           : "; no head view to check (" + h.message + ")"));
      ROS_WARN(
          "pick_executive: clear_table: nothing graspable from the fixed pregrasp (%s), but the head sees %zu "
          "object(s) on the table: aiming the next pregrasps at them",
          s.message.c_str(), clusters.size());
      automatic = true;
      pickup.pregrasp = PickupGoal::AUTO;
      // A look, not a failed grasp: it does not count towards max_consecutive_failures (measured on a generated
      // pile, 2026-12-18: after three grasps that closed on nothing it was the fourth failure in a row and ended the
      // clearing before the head's first pregrasp). It happens once per clearing.
      look_only = true;
    }
    if (!look_only && ++failures >= max_failures)
      return stop(ClearTableResult::TOO_MANY_FAILURES,
                  std::to_string(failures) + " pickups in a row failed, the last: " + s.message);
    const Status back = retreat();
    if (back.code == PickupResult::PREEMPTED) return stop(ClearTableResult::PREEMPTED, back.message);
    if (!back.ok()) ROS_WARN("pick_executive: clear_table: %s", back.message.c_str());
  }
  stop(ClearTableResult::MAX_ATTEMPTS, std::to_string(max_attempts) + " pickups made");
}

}  // namespace pick_executive
