#include "grasp_tester.h"

#include <std_srvs/Trigger.h>

#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_sensor_msgs/tf2_sensor_msgs.h>

#include <sensor_msgs/point_cloud2_iterator.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace grasp_rviz {

using grasp_adjust::AdjustGraspGoal;
using grasp_adjust::AdjustGraspResult;
using grasp_adjust::Box;
using grasp_adjust::BoxId;
using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerControl;
using visualization_msgs::InteractiveMarkerFeedback;
using visualization_msgs::Marker;
using visualization_msgs::MarkerArray;

namespace {

constexpr char kMarkerName[] = "grasp";

const char* modeName(uint8_t mode) {
  switch (mode) {
    case AdjustGraspGoal::GLOBAL_SEARCH:
      return "global search";
    case AdjustGraspGoal::LOCAL_SEARCH:
      return "local adjust";
    default:
      return "score";
  }
}

/// One box of the model as a cube marker at @p pose (of frame G).
Marker boxMarker(const Box& box, const Eigen::Isometry3d& pose, float r, float g, float b, float a) {
  Marker m;
  m.type = Marker::CUBE;
  m.action = Marker::ADD;
  m.pose = tf2::toMsg(Eigen::Isometry3d(pose * Eigen::Translation3d(box.centre().cast<double>())));
  m.scale.x = box.size().x();
  m.scale.y = box.size().y();
  m.scale.z = box.size().z();
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  return m;
}

Eigen::Isometry3d fromPose(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d out;
  tf2::fromMsg(p, out);
  return out;
}

std::string breakdown(const grasp_adjust::GraspCandidate& c, uint8_t mode, size_t viable, double search_time) {
  const auto& f = c.features;
  char text[512];
  std::snprintf(text, sizeof(text),
                "%s: cost %.3f (%zu viable, %.0f ms)\npoints %.2f  normals %.2f  symmetry %.2f\n"
                "centroid %.3f m  collisions %.0f\ntranslation %.4f m2  rotation %.3f\n"
                "target %u  space %u  collision %u pts  opening %.3f m",
                modeName(mode), c.cost, viable, 1e3 * search_time, f.point_cost, f.normals, f.symmetry,
                f.centroid_error, f.collision_count, f.translation_cost, f.rotation_cost, f.target_points,
                f.space_points, f.collision_points, c.gripper_opening);
  return text;
}

}  // namespace

GraspTester::GraspTester(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), tf_listener_(tf_buffer_) {
  // The marker's frame; empty: the frame of the first cloud on `cloud` (a fixed frame such as base_footprint keeps
  // the marker in place while the hand moves).
  pnh_.param<std::string>("frame", frame_, "base_footprint");
  // Table surface height along the frame's z (the paper's table removal); has_table false: no table.
  pnh_.param("table_height", table_height_, table_height_);
  pnh_.param("has_table", has_table_, has_table_);
  // Candidates drawn from a search result (best first).
  pnh_.param("max_results", max_results_, max_results_);
  // "Execute": the pick executive's pregrasp is the marker's grasp backed off this far along Gx (its ~backoff).
  pnh_.param("pregrasp_backoff", pregrasp_backoff_, pregrasp_backoff_);
  // "Snap to cloud": centroid of the cloud points within this distance of the target box centre.
  pnh_.param("snap_radius", snap_radius_, snap_radius_);
  pnh_.param("lift_height", lift_height_, lift_height_);
  std::string map;
  pnh_.param<std::string>("colour_map", map, colourMapName(ColourMap::kViridis));
  bool known = false;
  for (ColourMap m : colourMaps()) {
    if (map == colourMapName(m)) colour_map_ = m, known = true;
  }
  if (!known) ROS_ERROR("grasp_tester: ~colour_map '%s' unknown (viridis, jet, grey); using viridis", map.c_str());
  if (!(max_results_ >= 1)) {
    ROS_ERROR("grasp_tester: ~max_results must be >= 1, not %d; using 10", max_results_);
    max_results_ = 10;
  }
  if (!(pregrasp_backoff_ >= 0.0) || !(snap_radius_ > 0.0) || !std::isfinite(table_height_)) {
    ROS_ERROR("grasp_tester: ~pregrasp_backoff must be >= 0, ~snap_radius > 0, ~table_height finite; using defaults");
    pregrasp_backoff_ = 0.10, snap_radius_ = 0.08, table_height_ = 0.75;
  }
  std::string model_file;
  pnh_.param<std::string>("gripper_model", model_file, "");  // as grasp_adjust's ~gripper_model; empty: defaults
  if (!model_file.empty()) {
    try {
      model_ = grasp_adjust::GripperModel::fromYamlFile(model_file);
    } catch (const std::exception& e) {
      ROS_ERROR("grasp_tester: %s; drawing the default gripper model", e.what());
    }
  }
  std::vector<double> xyz{0.6, 0.0, 0.75 + 0.18 + 0.186}, rpy{0.0, M_PI / 2, 0.0};  // the paper's top pregrasp
  pnh_.param("initial_xyz", xyz, xyz);
  pnh_.param("initial_rpy", rpy, rpy);
  if (xyz.size() != 3 || rpy.size() != 3) {
    ROS_ERROR("grasp_tester: ~initial_xyz and ~initial_rpy need 3 numbers each; using the top pregrasp");
    xyz = {0.6, 0.0, 1.116}, rpy = {0.0, M_PI / 2, 0.0};
  }
  const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX());
  pose_.position.x = xyz[0], pose_.position.y = xyz[1], pose_.position.z = xyz[2];
  pose_.orientation = tf2::toMsg(q);

  results_pub_ = pnh_.advertise<MarkerArray>("results", 1, true);
  pose_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("pose", 1, true);
  // Clients without their own spin threads: results arrive on this node's spinner, like the marker feedback.
  adjust_client_ = std::make_unique<AdjustClient>(nh_, "adjust_grasp", false);
  pickup_client_ = std::make_unique<PickupClient>(nh_, "pickup", false);
  reset_client_ = nh_.serviceClient<std_srvs::Trigger>("reset");  // the simulator's: reload the scene
  server_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(pnh_.getNamespace(), "", false);

  auto entry = [this](auto fn) { return [this, fn](const MenuFeedback&) { (this->*fn)(); }; };
  menu_.insert("Score this pose", [this](const MenuFeedback&) { adjust(AdjustGraspGoal::SINGLE_POSE); });
  menu_.insert("Local adjust", [this](const MenuFeedback&) { adjust(AdjustGraspGoal::LOCAL_SEARCH); });
  menu_.insert("Global search", [this](const MenuFeedback&) { adjust(AdjustGraspGoal::GLOBAL_SEARCH); });
  menu_.insert("Move marker to the chosen grasp", entry(&GraspTester::moveToChosen));
  menu_.insert("Snap to cloud", entry(&GraspTester::requestSnap));
  menu_.insert("Execute grasp", entry(&GraspTester::execute));
  global_before_execute_ = menu_.insert("Global search before executing", [this](const MenuFeedback&) {
    interactive_markers::MenuHandler::CheckState s;
    menu_.getCheckState(global_before_execute_, s);
    menu_.setCheckState(global_before_execute_, s == interactive_markers::MenuHandler::CHECKED
                                                    ? interactive_markers::MenuHandler::UNCHECKED
                                                    : interactive_markers::MenuHandler::CHECKED);
    menu_.reApply(*server_);
    server_->applyChanges();
  });
  menu_.setCheckState(global_before_execute_, interactive_markers::MenuHandler::UNCHECKED);
  menu_.insert("Reset scene (simulator)", entry(&GraspTester::resetScene));

  if (frame_.empty()) {
    cloud_sub_ = nh_.subscribe("cloud", 1, &GraspTester::onCloud, this);  // only until the frame is known
  } else {
    createMarker();
  }
}

void GraspTester::createMarker() {
  InteractiveMarker im;
  im.header.frame_id = frame_;
  im.name = kMarkerName;
  im.description = "grasp tester (right-click: menu)";
  im.pose = pose_;
  im.scale = 0.18f;  // m: controls just around the hand, not over the objects
  InteractiveMarkerControl body;
  body.name = "menu";
  body.interaction_mode = InteractiveMarkerControl::MENU;
  body.always_visible = true;
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger})
    body.markers.push_back(boxMarker(model_.box(id), identity, 0.6f, 0.6f, 0.65f, 0.9f));
  body.markers.push_back(boxMarker(model_.box(BoxId::kTarget), identity, 0.1f, 0.9f, 0.2f, 0.35f));
  im.controls.push_back(body);
  // 6 DOF: move and rotate about each axis of the marker.
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    InteractiveMarkerControl c;
    c.orientation.w = 1.0;
    (a == 0 ? c.orientation.x : a == 1 ? c.orientation.z : c.orientation.y) = 1.0;  // rviz: y is the z axis
    const double n = std::sqrt(2.0);
    c.orientation.w /= n, c.orientation.x /= n, c.orientation.y /= n, c.orientation.z /= n;
    c.name = std::string("move_") + axes[a];
    c.interaction_mode = InteractiveMarkerControl::MOVE_AXIS;
    im.controls.push_back(c);
    c.name = std::string("rotate_") + axes[a];
    c.interaction_mode = InteractiveMarkerControl::ROTATE_AXIS;
    im.controls.push_back(c);
  }
  server_->insert(im, [this](const MenuFeedback& fb) { onFeedback(fb); });
  menu_.apply(*server_, kMarkerName);
  server_->applyChanges();
  have_marker_ = true;
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame_;
  p.header.stamp = ros::Time::now();
  p.pose = pose_;
  pose_pub_.publish(p);
  ROS_INFO("grasp_tester: marker '%s' in frame %s", kMarkerName, frame_.c_str());
}

void GraspTester::onFeedback(const MenuFeedback& fb) {
  if (fb->event_type != InteractiveMarkerFeedback::POSE_UPDATE && fb->event_type != InteractiveMarkerFeedback::MOUSE_UP)
    return;
  // rviz sends the pose in the marker's frame; anything else (a hand-made feedback) is transformed first.
  geometry_msgs::PoseStamped in;
  in.header = fb->header;
  in.pose = fb->pose;
  const double norm =
      std::sqrt(in.pose.orientation.x * in.pose.orientation.x + in.pose.orientation.y * in.pose.orientation.y +
                in.pose.orientation.z * in.pose.orientation.z + in.pose.orientation.w * in.pose.orientation.w);
  if (!std::isfinite(norm) || norm < 1e-6) {
    ROS_WARN_THROTTLE(2.0, "grasp_tester: ignoring a marker pose with a zero or non-finite quaternion");
    return;
  }
  in.pose.orientation.x /= norm, in.pose.orientation.y /= norm, in.pose.orientation.z /= norm,
      in.pose.orientation.w /= norm;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!in.header.frame_id.empty() && in.header.frame_id != frame_) {
    try {
      in = tf_buffer_.transform(in, frame_, ros::Duration(0.2));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(2.0, "grasp_tester: marker pose in %s, not %s: %s", in.header.frame_id.c_str(), frame_.c_str(),
                        e.what());
      return;
    }
  }
  pose_ = in.pose;
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame_;
  p.header.stamp = ros::Time::now();
  p.pose = pose_;
  pose_pub_.publish(p);
}

void GraspTester::adjust(uint8_t mode) {
  if (!adjust_client_->isServerConnected()) {
    report("adjust_grasp: no action server (is grasp_adjust running?)", true);
    return;
  }
  AdjustGraspGoal goal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    goal.intended_pose.header.frame_id = frame_;
    goal.intended_pose.header.stamp = ros::Time(0);  // latest transform
    goal.intended_pose.pose = pose_;
  }
  goal.mode = mode;
  goal.has_table = has_table_;
  goal.table_height = table_height_;
  goal.max_results = static_cast<uint32_t>(max_results_);
  ROS_INFO("grasp_tester: %s requested", modeName(mode));
  adjust_client_->sendGoal(
      goal, [this, mode](const actionlib::SimpleClientGoalState& s, const grasp_adjust::AdjustGraspResultConstPtr& r) {
        onAdjustDone(mode, s, r);
      });
}

void GraspTester::onAdjustDone(uint8_t mode, const actionlib::SimpleClientGoalState& state,
                               const grasp_adjust::AdjustGraspResultConstPtr& result) {
  if (!result) {
    report(std::string(modeName(mode)) + ": " + state.toString() + " without a result", true);
    return;
  }
  if (result->error_code != AdjustGraspResult::SUCCESS || result->grasps.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      chosen_ = geometry_msgs::PoseStamped();
    }
    report(std::string(modeName(mode)) + " failed (code " + std::to_string(result->error_code) +
               "): " + result->error_message,
           true);
    return;
  }
  publishCandidates(mode, *result);
}

void GraspTester::publishCandidates(uint8_t mode, const AdjustGraspResult& result) {
  MarkerArray array;
  Marker clear;
  clear.action = Marker::DELETEALL;
  array.markers.push_back(clear);
  const size_t shown = std::min(result.grasps.size(), static_cast<size_t>(max_results_));
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (size_t i = 0; i < shown; ++i)
    low = std::min(low, result.grasps[i].cost), high = std::max(high, result.grasps[i].cost);
  int id = 0;
  for (size_t i = shown; i-- > 0;) {  // worst first, so the chosen one is drawn last
    const auto& c = result.grasps[i];
    const Eigen::Isometry3d pose = fromPose(c.pose.pose);
    // Bright (top of the map) = low cost = good.
    const Rgb rgb = colourAt(colour_map_, 1.0 - normalise(c.cost, low, high));
    const bool chosen = i == 0;
    std::vector<BoxId> boxes{BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger};
    if (chosen) boxes.push_back(BoxId::kTarget);
    for (BoxId b : boxes) {
      Marker m = b == BoxId::kTarget ? boxMarker(model_.box(b), pose, 0.1f, 0.9f, 0.2f, 0.4f)
                                     : boxMarker(model_.box(b), pose, rgb.r, rgb.g, rgb.b, chosen ? 0.95f : 0.3f);
      m.header = c.pose.header;
      m.ns = chosen ? "chosen" : "candidates";
      m.id = id++;
      array.markers.push_back(m);
    }
  }
  const auto& best = result.grasps.front();
  Marker text;
  text.header = best.pose.header;
  text.ns = "breakdown";
  text.id = 0;
  text.type = Marker::TEXT_VIEW_FACING;
  text.action = Marker::ADD;
  text.pose.position = best.pose.pose.position;
  text.pose.position.z += 0.2;  // above the hand and the marker's rings
  text.pose.orientation.w = 1.0;
  text.scale.z = 0.012;
  text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
  text.text = breakdown(best, mode, result.grasps.size(), result.search_time);
  array.markers.push_back(text);
  results_pub_.publish(array);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    chosen_ = best.pose;
  }
  ROS_INFO("grasp_tester: %s", text.text.c_str());
}

void GraspTester::report(const std::string& text, bool error) {
  if (error)
    ROS_WARN("grasp_tester: %s", text.c_str());
  else
    ROS_INFO("grasp_tester: %s", text.c_str());
  MarkerArray array;
  Marker clear;
  clear.action = Marker::DELETEALL;
  array.markers.push_back(clear);
  Marker m;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    m.header.frame_id = frame_;
    m.pose = pose_;
  }
  m.ns = "status";
  m.type = Marker::TEXT_VIEW_FACING;
  m.action = Marker::ADD;
  m.pose.position.z += 0.2;
  m.pose.orientation = geometry_msgs::Quaternion();
  m.pose.orientation.w = 1.0;
  m.scale.z = 0.014;
  m.color.r = 1.0f;
  m.color.g = m.color.b = error ? 0.2f : 1.0f;
  m.color.a = 1.0f;
  m.text = text;
  array.markers.push_back(m);
  results_pub_.publish(array);
}

void GraspTester::setMarkerPose(const geometry_msgs::Pose& pose) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = pose;
  }
  std_msgs::Header h;
  h.frame_id = frame_;
  server_->setPose(kMarkerName, pose, h);
  server_->applyChanges();
  geometry_msgs::PoseStamped p;
  p.header = h;
  p.header.stamp = ros::Time::now();
  p.pose = pose;
  pose_pub_.publish(p);
}

void GraspTester::moveToChosen() {
  geometry_msgs::PoseStamped chosen;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    chosen = chosen_;
  }
  if (chosen.header.frame_id.empty()) return report("no chosen grasp yet: run a search first", true);
  try {
    if (chosen.header.frame_id != frame_) chosen = tf_buffer_.transform(chosen, frame_, ros::Duration(0.5));
  } catch (const tf2::TransformException& e) {
    return report(std::string("chosen grasp: ") + e.what(), true);
  }
  setMarkerPose(chosen.pose);
}

void GraspTester::requestSnap() {
  std::lock_guard<std::mutex> lock(mutex_);
  snap_pending_ = true;
  // One cloud is enough: the subscription ends in onCloud, so the tester costs nothing while nobody snaps.
  if (!cloud_sub_) cloud_sub_ = nh_.subscribe("cloud", 1, &GraspTester::onCloud, this);
}

void GraspTester::onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud) {
  bool create = false, snap = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frame_.empty()) {
      if (cloud->header.frame_id.empty()) {
        ROS_WARN_THROTTLE(5.0, "grasp_tester: cloud without a frame_id; waiting for one that has it");
        return;
      }
      frame_ = cloud->header.frame_id;
      create = true;
    }
    snap = snap_pending_;
    snap_pending_ = false;
    cloud_sub_.shutdown();
  }
  if (create) createMarker();
  if (!snap) return;
  sensor_msgs::PointCloud2 local;
  try {
    const auto t = tf_buffer_.lookupTransform(frame_, cloud->header.frame_id, cloud->header.stamp, ros::Duration(0.5));
    tf2::doTransform(*cloud, local, t);  // a copy: the input is shared with other subscribers
  } catch (const tf2::TransformException& e) {
    return report(std::string("snap: ") + e.what(), true);
  }
  Eigen::Isometry3d pose;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pose = fromPose(pose_);
  }
  const Eigen::Vector3d centre = pose * model_.box(BoxId::kTarget).centre().cast<double>();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t n = 0;
  try {
    for (sensor_msgs::PointCloud2ConstIterator<float> it(local, "x"); it != it.end(); ++it) {
      const Eigen::Vector3d p(it[0], it[1], it[2]);
      if (!p.allFinite() || (has_table_ && p.z() < table_height_ + 0.005)) continue;
      if ((p - centre).norm() <= snap_radius_) sum += p, ++n;
    }
  } catch (const std::runtime_error& e) {
    return report(std::string("snap: cloud without x/y/z fields: ") + e.what(), true);
  }
  if (n == 0) {
    char text[128];
    std::snprintf(text, sizeof(text), "snap: no cloud points above the table within %.2f m of the target box",
                  snap_radius_);
    return report(text, true);
  }
  pose.translation() += sum / static_cast<double>(n) - centre;
  setMarkerPose(tf2::toMsg(pose));
  report("snapped onto " + std::to_string(n) + " cloud points", false);
}

void GraspTester::execute() {
  if (!pickup_client_->isServerConnected())
    return report("pickup: no action server (is pick_executive running?)", true);
  interactive_markers::MenuHandler::CheckState global;
  menu_.getCheckState(global_before_execute_, global);
  pick_executive::PickupGoal goal;
  goal.pregrasp = pick_executive::PickupGoal::GIVEN;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    goal.given_pregrasp.header.frame_id = frame_;
    // The executive looks from the pregrasp and grasps straight ahead of it: back the marker's grasp off.
    const Eigen::Isometry3d grasp = fromPose(pose_);
    goal.given_pregrasp.pose = tf2::toMsg(Eigen::Isometry3d(grasp * Eigen::Translation3d(-pregrasp_backoff_, 0, 0)));
  }
  goal.given_pregrasp.header.stamp = ros::Time::now();
  goal.use_global = global == interactive_markers::MenuHandler::CHECKED;
  goal.use_reactive = true;
  goal.lift_height = lift_height_;
  report(std::string("executing (") + (goal.use_global ? "global search, " : "") + "local adjust, reactive grasp)",
         false);
  pickup_client_->sendGoal(goal, [this](const actionlib::SimpleClientGoalState& s,
                                        const pick_executive::PickupResultConstPtr& r) { onPickupDone(s, r); });
}

void GraspTester::onPickupDone(const actionlib::SimpleClientGoalState& state,
                               const pick_executive::PickupResultConstPtr& result) {
  if (!result) return report("pickup: " + state.toString() + " without a result", true);
  double total = 0;
  for (double t : result->phase_times) total += t;
  char text[96];
  std::snprintf(text, sizeof(text), " (%zu phases, %.1f s)", result->phase_times.size(), total);
  report(result->success ? std::string("pickup succeeded") + text
                         : "pickup failed (code " + std::to_string(result->error_code) + "): " + result->error_message,
         !result->success);
}

void GraspTester::resetScene() {
  std_srvs::Trigger srv;
  if (!reset_client_.waitForExistence(ros::Duration(1.0)))
    return report("reset: no " + reset_client_.getService() + " service (only the simulator can reset)", true);
  if (!reset_client_.call(srv)) return report("reset: the call to " + reset_client_.getService() + " failed", true);
  if (!srv.response.success) return report("reset: " + srv.response.message, true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    chosen_ = geometry_msgs::PoseStamped();
  }
  report("reset: " + srv.response.message, false);
}

}  // namespace grasp_rviz
