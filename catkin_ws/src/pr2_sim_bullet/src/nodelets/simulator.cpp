#include "simulator.h"

#include "pr2_sim_bullet/urdf_loader.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <gripper_stereo_driver/ProjectorState.h>
#include <reactive_tactile/PressureState.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pr2_sim_bullet {

namespace {

sensor_msgs::CameraInfoPtr toInfo(const Calibration& c, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::CameraInfoPtr msg(new sensor_msgs::CameraInfo);
  msg->header.frame_id = frame;
  msg->header.stamp = stamp;
  msg->width = c.width;
  msg->height = c.height;
  msg->distortion_model = "plumb_bob";
  msg->D.assign(c.D.begin(), c.D.end());
  std::copy(c.K.begin(), c.K.end(), msg->K.begin());
  std::copy(c.R.begin(), c.R.end(), msg->R.begin());
  std::copy(c.P.begin(), c.P.end(), msg->P.begin());
  return msg;
}

sensor_msgs::ImagePtr toImage(const cv::Mat& m, const std::string& encoding, const std::string& frame,
                              const ros::Time& stamp) {
  sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
  msg->header.frame_id = frame;
  msg->header.stamp = stamp;
  msg->width = m.cols;
  msg->height = m.rows;
  msg->encoding = encoding;
  msg->step = static_cast<uint32_t>(m.cols * m.elemSize());
  msg->data.resize(static_cast<size_t>(msg->step) * m.rows);
  for (int r = 0; r < m.rows; ++r)
    std::copy(m.ptr<uint8_t>(r), m.ptr<uint8_t>(r) + msg->step, &msg->data[r * msg->step]);
  return msg;
}

geometry_msgs::TransformStamped toTf(const Eigen::Isometry3d& t, const std::string& parent, const std::string& child,
                                     const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  const Eigen::Quaterniond q(t.linear());
  msg.transform.translation.x = t.translation().x();
  msg.transform.translation.y = t.translation().y();
  msg.transform.translation.z = t.translation().z();
  msg.transform.rotation.x = q.x();
  msg.transform.rotation.y = q.y();
  msg.transform.rotation.z = q.z();
  msg.transform.rotation.w = q.w();
  return msg;
}

geometry_msgs::Pose toPose(const Eigen::Isometry3d& t) {
  geometry_msgs::Pose p;
  const Eigen::Quaterniond q(t.linear());
  p.position.x = t.translation().x();
  p.position.y = t.translation().y();
  p.position.z = t.translation().z();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  p.orientation.w = q.w();
  return p;
}

double positiveParam(ros::NodeHandle& pnh, const std::string& name, double fallback) {
  double v = fallback;
  pnh.param(name, v, fallback);
  if (!(v > 0) || !std::isfinite(v)) {
    ROS_ERROR("~%s must be positive, not %f; using %f", name.c_str(), v, fallback);
    v = fallback;
  }
  return v;
}

const char* kLeftOptical = "r_gripper_stereo_left_optical_frame";

}  // namespace

Simulator::Simulator(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const std::string share = ros::package::getPath("pr2_sim_bullet");
  std::string scene_path, urdf_path;
  pnh_.param<std::string>("scene", scene_path, share + "/scenes/soup_can.yaml");
  pnh_.param<std::string>("gripper_urdf", urdf_path, share + "/urdf/pr2_gripper.urdf");
  camera_rate_ = positiveParam(pnh_, "camera_rate", 10.0);           // Hz of simulated time, both camera pairs
  pressure_rate_ = positiveParam(pnh_, "pressure_rate", 25.0);       // Hz, the PR2's fingertip sensor rate
  tf_rate_ = positiveParam(pnh_, "tf_rate", 50.0);                   // Hz
  real_time_factor_ = positiveParam(pnh_, "real_time_factor", 1.0);  // simulated s per wall s at most
  noise_sd_ = positiveParam(pnh_, "image_noise", 2.0);               // grey levels of sensor noise
  int mode = 2;  // projector: 0 off, 1 on, 2 alternate (gripper_stereo_driver/ProjectorState)
  pnh_.param("projector_mode", mode, mode);
  if (mode < 0 || mode > 2) {
    ROS_ERROR("~projector_mode must be 0, 1 or 2, not %d; using 2 (alternate)", mode);
    mode = 2;
  }
  projector_mode_ = static_cast<ProjectorMode>(mode);
  std::string encoding;
  pnh_.param<std::string>("encoding", encoding, "bayer_bggr8");
  if (encoding != "bayer_bggr8" && encoding != "mono8") {
    ROS_ERROR("~encoding must be bayer_bggr8 or mono8, not '%s'; using bayer_bggr8", encoding.c_str());
    encoding = "bayer_bggr8";
  }
  bayer_ = encoding == "bayer_bggr8";
  // Canvas pixels per image pixel at the image centre (RenderParams::canvas_scale): 1 for the densest sampling.
  pnh_.param("canvas_scale", render_params_.canvas_scale, render_params_.canvas_scale);
  if (!(render_params_.canvas_scale >= 0.5 && render_params_.canvas_scale <= 2)) {
    ROS_ERROR("~canvas_scale must lie in [0.5, 2], not %g; using %g", render_params_.canvas_scale,
              RenderParams().canvas_scale);
    render_params_.canvas_scale = RenderParams().canvas_scale;
  }

  HandParams hand;
  // Bullet friction anchors on the fingertip pads (on by default): without them a heavy object held off its centre
  // creeps down the pads during a carry (README, "Physics"). A parameter so that experiments can compare both.
  pnh_.param("friction_anchors", hand.friction_anchors, hand.friction_anchors);
  WorldParams physics;
  // Friction rows per contact (2; 1 is Bullet's default, README "Physics"). A parameter so that experiments can
  // compare both; World rejects anything else.
  pnh_.param("friction_directions", physics.friction_directions, physics.friction_directions);
  if (physics.friction_directions != 1 && physics.friction_directions != 2) {
    ROS_ERROR("~friction_directions must be 1 or 2, not %d; using %d", physics.friction_directions,
              WorldParams().friction_directions);
    physics.friction_directions = WorldParams().friction_directions;
  }
  world_ = std::make_unique<World>(physics, hand);
  try {
    scene_ = loadSceneFile(scene_path);
  } catch (const SceneError& e) {
    ROS_ERROR("simulator: %s; starting with an empty table", e.what());
  }
  // Home: over the table centre, G x pointing down, fingertips ~home_clearance above the table: by default the
  // paper's top pregrasp (0.18 m); scenes with taller objects (a 19 cm bottle) need the hand higher, or the load
  // is refused because hand and object would start interpenetrating.
  const double home_clearance = positiveParam(pnh_, "home_clearance", 0.18);
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
  home.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  home.translation() =
      Eigen::Vector3d(scene_.table.centre.x(), scene_.table.centre.y(), scene_.table.height + home_clearance + 0.186);
  try {
    world_->setGripper(loadGripperUrdf(urdf_path), home);
    world_->load(scene_);
  } catch (const std::exception& e) {
    ROS_FATAL("simulator: cannot start: %s", e.what());
    throw;
  }
  // Head stereo pair: fixed above and behind the table, looking at its centre.
  const Eigen::Vector3d centre(scene_.table.centre.x(), scene_.table.centre.y(), scene_.table.height);
  head_left_ =
      opticalFrameLookingAt(centre + Eigen::Vector3d(-0.75, 0.045, 0.6), centre + Eigen::Vector3d(0, 0.045, 0));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  joints_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  truth_pub_ = nh_.advertise<geometry_msgs::PoseArray>("ground_truth/object_poses", 10);
  pressure_pub_ = nh_.advertise<reactive_tactile::PressureState>("pressure", 10);
  projector_pub_ = nh_.advertise<gripper_stereo_driver::ProjectorState>("gripper_stereo/projector_state", 10);
  const char* sides[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const std::string g = std::string("gripper_stereo/") + sides[k], h = std::string("head_stereo/") + sides[k];
    gripper_pubs_[k] = {nh_.advertise<sensor_msgs::Image>(g + "/image_raw", 2),
                        nh_.advertise<sensor_msgs::CameraInfo>(g + "/camera_info", 2),
                        nh_.advertise<sensor_msgs::Image>(g + "/depth_ground_truth", 2)};
    head_pubs_[k] = {nh_.advertise<sensor_msgs::Image>(h + "/image_raw", 2),
                     nh_.advertise<sensor_msgs::CameraInfo>(h + "/camera_info", 2),
                     nh_.advertise<sensor_msgs::Image>(h + "/depth_ground_truth", 2)};
  }
  load_srv_ = nh_.advertiseService("load_scene", &Simulator::onLoadScene, this);
  reset_srv_ = nh_.advertiseService("reset", &Simulator::onReset, this);
  projector_srv_ = nh_.advertiseService("set_projector_mode", &Simulator::onSetProjector, this);
  poses_srv_ = nh_.advertiseService("get_object_poses", &Simulator::onGetPoses, this);
  move_server_ =
      std::make_unique<actionlib::SimpleActionServer<reactive_tactile::MoveGripperAction>>(nh_, "move_gripper", false);
  gripper_server_ = std::make_unique<actionlib::SimpleActionServer<reactive_tactile::GripperCommandAction>>(
      nh_, "gripper_command", false);
  move_server_->start();
  gripper_server_->start();

  // Static frames: world = base_footprint (the simulated robot stands at the origin), the gripper's sensor frames,
  // the head cameras.
  const ros::Time zero(0.0);
  std::vector<geometry_msgs::TransformStamped> fixed;
  fixed.push_back(toTf(Eigen::Isometry3d::Identity(), world_frame_, "base_footprint", zero));
  for (const auto& [name, pose] : world_->gripper().frames) {
    fixed.push_back(toTf(pose, world_->gripper().palm.name, name, zero));
  }
  fixed.push_back(toTf(head_left_, world_frame_, "head_stereo_left_optical_frame", zero));
  fixed.push_back(toTf(head_left_ * Eigen::Translation3d(head_baseline_, 0, 0), world_frame_,
                       "head_stereo_right_optical_frame", zero));
  static_tf_.sendTransform(fixed);
  thread_ = std::thread(&Simulator::run, this);
}

Simulator::~Simulator() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void Simulator::run() {
  // The OpenGL context lives in this thread, which does all the rendering.
  try {
    renderer_ = std::make_unique<Renderer>(render_params_);
    auto rig = std::make_unique<StereoRig>(*renderer_, CameraModel::wge100Gripper());
    std::lock_guard<std::mutex> lock(mutex_);
    rig->setMode(projector_mode_);
    gripper_rig_ = std::move(rig);
  } catch (const std::exception& e) {
    ROS_ERROR("simulator: no rendering (%s); cameras stay silent", e.what());
  }
  const auto wall_start = std::chrono::steady_clock::now();
  while (running_ && ros::ok()) {
    stepOnce();
    // Pace simulated time to at most real_time_factor times the wall clock.
    double sim;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sim = now();
    }
    const auto due = wall_start + std::chrono::duration<double>(sim / real_time_factor_);
    if (due > std::chrono::steady_clock::now()) std::this_thread::sleep_until(due);
  }
}

void Simulator::stepOnce() {
  std::lock_guard<std::mutex> lock(mutex_);
  world_->step();
  updateActions();
  const double t = now();
  const ros::Time stamp(std::max(t, 1e-9));
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_pub_.publish(clock);
  if (t >= next_tf_) {
    next_tf_ = t + 1.0 / tf_rate_;
    publishTf(stamp);
  }
  if (t >= next_pressure_) {
    next_pressure_ = t + 1.0 / pressure_rate_;
    const PressureReading r = pressure_.read(world_->fingertipContacts(), t - last_pressure_);
    last_pressure_ = t;
    reactive_tactile::PressureStatePtr msg(new reactive_tactile::PressureState);
    msg->header.stamp = stamp;
    msg->l_finger_tip.assign(r[0].begin(), r[0].end());
    msg->r_finger_tip.assign(r[1].begin(), r[1].end());
    pressure_pub_.publish(msg);
  }
  if (t >= next_camera_) {
    next_camera_ = t + 1.0 / camera_rate_;
    publishCameras(stamp);
  }
}

void Simulator::publishTf(const ros::Time& stamp) {
  const GripperDescription& g = world_->gripper();
  const Eigen::Isometry3d palm = world_->palmPose();
  std::vector<geometry_msgs::TransformStamped> tfs;
  tfs.push_back(toTf(palm, world_frame_, g.palm.name, stamp));
  for (int f = 0; f < 2; ++f)
    tfs.push_back(toTf(palm.inverse() * world_->fingertipPose(f), g.palm.name, g.fingers[f].link.name, stamp));
  tf_.sendTransform(tfs);
  sensor_msgs::JointStatePtr joints(new sensor_msgs::JointState);
  joints->header.stamp = stamp;
  for (int f = 0; f < 2; ++f) {
    joints->name.push_back(g.fingers[f].joint);
    joints->position.push_back(world_->fingerPosition(f));
  }
  joints_pub_.publish(joints);
  if (truth_pub_.getNumSubscribers() > 0) {
    // Ground truth for evaluation, in the order of the scene's objects (names: the get_object_poses service).
    geometry_msgs::PoseArrayPtr truth(new geometry_msgs::PoseArray);
    truth->header.stamp = stamp;
    truth->header.frame_id = world_frame_;
    for (const std::string& name : world_->objectNames()) truth->poses.push_back(toPose(world_->objectPose(name)));
    truth_pub_.publish(truth);
  }
}

void Simulator::publishPair(const StereoFrame& frame, const std::string& left_frame, const ros::Time& stamp,
                            CameraPubs (&pubs)[2], const CameraModel& camera, double baseline) {
  const RenderOutput* out[2] = {&frame.left, &frame.right};
  // ROS stereo convention (image_geometry's StereoCameraModel asserts it): both cameras of a rectified pair carry
  // the left optical frame, the baseline lives in the right P. The right optical frame is still on tf.
  const std::string frames[2] = {left_frame, left_frame};
  for (int k = 0; k < 2; ++k) {
    // One stamp for both images of the pair and their calibrations.
    pubs[k].image.publish(
        toImage(toRawImage(out[k]->colour, bayer_, noise_sd_, static_cast<uint32_t>(frame.sequence * 2 + k + 1)),
                bayer_ ? "bayer_bggr8" : "mono8", frames[k], stamp));
    pubs[k].info.publish(toInfo(camera.calibration(k == 0 ? 0.0 : baseline), frames[k], stamp));
    if (!out[k]->depth.empty() && pubs[k].depth.getNumSubscribers() > 0)
      pubs[k].depth.publish(toImage(out[k]->depth, "32FC1", frames[k], stamp));
  }
}

void Simulator::publishCameras(const ros::Time& stamp) {
  if (!renderer_) return;
  auto wanted = [](CameraPubs(&p)[2]) {
    for (const CameraPubs& c : p) {
      if (c.image.getNumSubscribers() + c.info.getNumSubscribers() + c.depth.getNumSubscribers() > 0) return true;
    }
    return false;
  };
  // Ground-truth depth costs a third of a render: drawn only while someone listens.
  auto depth_wanted = [](CameraPubs(&p)[2]) {
    return p[0].depth.getNumSubscribers() + p[1].depth.getNumSubscribers() > 0;
  };
  if (wanted(gripper_pubs_) || projector_pub_.getNumSubscribers() > 0) {
    const StereoFrame frame = gripper_rig_->capture(*world_, depth_wanted(gripper_pubs_));
    publishPair(frame, kLeftOptical, stamp, gripper_pubs_, gripper_rig_->camera(), 0.03);
    gripper_stereo_driver::ProjectorStatePtr state(new gripper_stereo_driver::ProjectorState);
    state->header.stamp = stamp;
    state->mode = static_cast<uint8_t>(gripper_rig_->mode());
    state->lit = frame.projector_on;
    projector_pub_.publish(state);
  }
  if (wanted(head_pubs_)) {
    StereoFrame frame;
    const std::vector<VisualPart> parts = world_->visuals();
    const bool depth = depth_wanted(head_pubs_);
    frame.left = renderer_->render(head_camera_, head_left_, parts, nullptr, depth);
    frame.right =
        renderer_->render(head_camera_, head_left_ * Eigen::Translation3d(head_baseline_, 0, 0), parts, nullptr, depth);
    publishPair(frame, "head_stereo_left_optical_frame", stamp, head_pubs_, head_camera_, head_baseline_);
  }
}

void Simulator::updateActions() {
  using reactive_tactile::MoveGripperResult;
  if (move_server_->isNewGoalAvailable()) {
    const auto goal = move_server_->acceptNewGoal();
    const geometry_msgs::Pose& p = goal->target_pose.pose;
    const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    MoveGripperResult result;
    result.outcome = MoveGripperResult::FAILED;
    if (!goal->target_pose.header.frame_id.empty() && goal->target_pose.header.frame_id != world_frame_ &&
        goal->target_pose.header.frame_id != "base_footprint") {
      result.message = "target_pose must be in '" + world_frame_ + "' or base_footprint, not '" +
                       goal->target_pose.header.frame_id + "'";
      move_server_->setAborted(result, result.message);
    } else if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-3) {
      result.message = "target_pose orientation is not a unit quaternion (norm " + std::to_string(q.norm()) + ")";
      move_server_->setAborted(result, result.message);
    } else {
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.linear() = q.normalized().toRotationMatrix();
      target.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
      try {
        world_->startMove(target, goal->speed > 0 ? goal->speed : 0.05, goal->stop_on_contact, goal->max_contact_force);
        move_active_ = true;
      } catch (const std::invalid_argument& e) {
        result.message = e.what();
        move_server_->setAborted(result, result.message);
      }
    }
  }
  if (move_active_ && move_server_->isPreemptRequested()) {
    world_->stopMove();
    move_active_ = false;
    MoveGripperResult result;
    result.outcome = MoveGripperResult::FAILED;
    result.message = "preempted";
    result.final_pose.header.frame_id = world_frame_;
    result.final_pose.pose = toPose(world_->palmPose());
    move_server_->setPreempted(result, "preempted");
  }
  if (move_active_ && world_->moveStatus().state != MoveStatus::State::kMoving) {
    const MoveStatus& s = world_->moveStatus();
    MoveGripperResult result;
    result.final_pose.header.frame_id = world_frame_;
    result.final_pose.header.stamp = ros::Time(std::max(now(), 1e-9));
    result.final_pose.pose = toPose(world_->palmPose());
    result.contact_link = s.contact_body;
    result.contact_force = s.contact_force;
    move_active_ = false;
    // Which link it pushed and where (mm in the link's frame): an unsensed stop's cause, in the client's logs.
    const std::string where = s.contact_hand_link.empty()
                                  ? std::string()
                                  : " on the " + s.contact_hand_link + " at (" +
                                        std::to_string(std::lround(1000 * s.contact_point_in_link.x())) + ", " +
                                        std::to_string(std::lround(1000 * s.contact_point_in_link.y())) + ", " +
                                        std::to_string(std::lround(1000 * s.contact_point_in_link.z())) + ") mm";
    if (s.state == MoveStatus::State::kReached) {
      result.outcome = MoveGripperResult::REACHED;
      move_server_->setSucceeded(result, "reached");
    } else if (s.state == MoveStatus::State::kContact) {
      result.outcome = MoveGripperResult::CONTACT;
      result.message = "stopped by contact with " + s.contact_body + where;
      move_server_->setSucceeded(result, result.message);
    } else {
      result.outcome = MoveGripperResult::BLOCKED;
      result.message = "blocked" + (s.contact_body.empty() ? std::string() : " by " + s.contact_body + where);
      move_server_->setAborted(result, result.message);
    }
  }

  using reactive_tactile::GripperCommandResult;
  if (gripper_server_->isNewGoalAvailable()) {
    const auto goal = gripper_server_->acceptNewGoal();
    const double effort = goal->max_effort > 0 ? goal->max_effort : world_->gripper().fingers[0].effort;
    if (!std::isfinite(goal->position) || !std::isfinite(effort)) {
      gripper_server_->setAborted(GripperCommandResult(), "position and max_effort must be finite");
    } else {
      world_->commandFingers(goal->position, effort);
      gripper_active_ = true;
      gripper_goal_time_ = now();
    }
  }
  if (gripper_active_ && gripper_server_->isPreemptRequested()) {
    gripper_active_ = false;
    gripper_server_->setPreempted();
  }
  if (gripper_active_) {
    const FingerStatus f = world_->fingerStatus();
    const double elapsed = now() - gripper_goal_time_;
    // Done when at the goal or stalled on an object (after the fingers had time to start), or after 10 s.
    if (f.reached || (f.stalled && elapsed > 0.3) || elapsed > 10.0) {
      GripperCommandResult result;
      result.position = f.gap;
      result.effort = f.effort;
      result.stalled = f.stalled;
      result.reached_goal = f.reached;
      gripper_active_ = false;
      gripper_server_->setSucceeded(result);
    }
  }
}

void Simulator::reload(const SceneDescription& scene) {
  // World time restarts with a scene; the published clock must not go back (action servers drop goals stamped
  // before their last one), so it carries on from where it was.
  const double before = now();
  world_->load(scene);  // throws, keeping the old scene, on a bad one
  scene_ = scene;
  time_offset_ = before - world_->time();
}

bool Simulator::onLoadScene(LoadScene::Request& req, LoadScene::Response& res) {
  const std::string path = !req.path.empty() && req.path[0] == '/'
                               ? req.path
                               : ros::package::getPath("pr2_sim_bullet") + "/scenes/" + req.path;
  try {
    SceneDescription scene = loadSceneFile(path);
    std::lock_guard<std::mutex> lock(mutex_);
    reload(scene);
    res.success = true;
    res.message = "loaded " + path;
  } catch (const SceneError& e) {
    res.success = false;
    res.message = std::string(e.what()) + " (the previous scene keeps running)";
    ROS_ERROR("load_scene: %s", res.message.c_str());
  }
  return true;
}

bool Simulator::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    reload(scene_);
    res.success = true;
    res.message = "scene reloaded, hand at home";
  } catch (const SceneError& e) {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool Simulator::onSetProjector(gripper_stereo_driver::SetProjectorMode::Request& req,
                               gripper_stereo_driver::SetProjectorMode::Response& res) {
  using gripper_stereo_driver::ProjectorState;
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.mode == ProjectorState::MODE_OFF || req.mode == ProjectorState::MODE_ON ||
      req.mode == ProjectorState::MODE_ALTERNATE) {
    projector_mode_ = static_cast<ProjectorMode>(req.mode);
    if (gripper_rig_) gripper_rig_->setMode(projector_mode_);
    res.success = true;
  } else {
    res.success = false;
    res.message = "mode must be 0 (off), 1 (on) or 2 (alternate), not " + std::to_string(req.mode);
  }
  return true;
}

bool Simulator::onGetPoses(GetObjectPoses::Request&, GetObjectPoses::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.frame_id = world_frame_;
  for (const std::string& name : world_->objectNames()) {
    res.names.push_back(name);
    res.poses.push_back(toPose(world_->objectPose(name)));
    const ObjectLocation where = world_->objectLocation(name);
    res.location.push_back(where == ObjectLocation::kOnTable ? GetObjectPoses::Response::ON_TABLE
                           : where == ObjectLocation::kInBin ? GetObjectPoses::Response::IN_BIN
                                                             : GetObjectPoses::Response::ELSEWHERE);
  }
  return true;
}

}  // namespace pr2_sim_bullet
