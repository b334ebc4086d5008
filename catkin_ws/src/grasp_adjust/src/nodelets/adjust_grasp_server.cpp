#include "adjust_grasp_server.h"

#include "ros_conversions.h"

#include <pcl_conversions/pcl_conversions.h>
#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cmath>
#include <sstream>

namespace grasp_adjust {

AdjustGraspServer::AdjustGraspServer(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_listener_(tf_buffer_, nh),
      action_server_(
          nh, "adjust_grasp", [this](const AdjustGraspGoalConstPtr& g) { execute(g); }, false),
      reconfigure_server_(pnh),
      diagnostics_(nh, pnh) {
  // Gravity-aligned frame in which the table height is given and yaw is searched (z up).
  pnh_.param<std::string>("working_frame", working_frame_, "base_footprint");
  pnh_.param("tf_timeout", tf_timeout_, 0.2);  // s to wait for a transform
  // Isolated-point filter (PrepareParams::outlier_*): not in dynamic_reconfigure, set at start.
  // Normals on the search region's image rectangle only (PrepareParams::crop_image; false: the whole image).
  pnh_.param("crop_image", prepare_params_.crop_image, true);
  pnh_.param("outlier_min_neighbours", prepare_params_.outlier_min_neighbours, 3);
  pnh_.param("outlier_radius", prepare_params_.outlier_radius, 0.01);
  if (prepare_params_.outlier_min_neighbours < 0 || !(prepare_params_.outlier_radius > 0)) {
    ROS_ERROR("~outlier_min_neighbours must be >= 0 and ~outlier_radius > 0 m; using 3 and 0.01");
    prepare_params_.outlier_min_neighbours = 3;
    prepare_params_.outlier_radius = 0.01;
  }
  // The hand whose own palm and fingers are removed from the cloud (its frame G; empty: no filter), with padding.
  pnh_.param<std::string>("self_frame", self_frame_, "r_gripper_palm_link");
  pnh_.param("self_padding", self_padding_, 0.01);
  if (!(self_padding_ >= 0) || !std::isfinite(self_padding_)) {
    ROS_ERROR("~self_padding must be a non-negative distance in m, not %f; using 0.01", self_padding_);
    self_padding_ = 0.01;
  }
  pnh_.param("max_markers", max_markers_, 5);  // results drawn in ~markers
  if (tf_timeout_ < 0 || !std::isfinite(tf_timeout_)) {
    ROS_ERROR("~tf_timeout must be a non-negative number of seconds, not %f; using 0.2", tf_timeout_);
    tf_timeout_ = 0.2;
  }
  std::string model_file;
  pnh_.param<std::string>("gripper_model", model_file, "");  // YAML box model; empty: design-notes defaults
  if (!model_file.empty()) {
    try {
      model_ = GripperModel::fromYamlFile(model_file);
    } catch (const ModelError& e) {
      ROS_ERROR("grasp_adjust: %s; keeping the default gripper model", e.what());
    }
  }
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  debug_cloud_pub_ = pnh_.advertise<sensor_msgs::PointCloud2>("debug_cloud", 1);
  cloud_sub_ = nh_.subscribe("cloud_in", 1, &AdjustGraspServer::cloudCallback, this);
  score_srv_ = nh_.advertiseService("score_grasp", &AdjustGraspServer::score, this);
  reconfigure_server_.setCallback([this](AdjustGraspConfig& c, uint32_t level) { reconfigure(c, level); });

  diagnostics_.setHardwareID("grasp_adjust");
  diagnostics_.add("grasp adjustment", this, &AdjustGraspServer::diagnose);
  diag_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.force_update(); });
  action_server_.start();
  ROS_INFO("grasp_adjust: serving %s in working frame '%s'", nh_.resolveName("adjust_grasp").c_str(),
           working_frame_.c_str());
}

void AdjustGraspServer::cloudCallback(const sensor_msgs::PointCloud2ConstPtr& cloud) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (clouds_received_ == 0) first_cloud_time_ = ros::Time::now();
    ++clouds_received_;
    recent_clouds_.push_back(cloud);
    if (recent_clouds_.size() > kRecentClouds) recent_clouds_.pop_front();
  }
  cloud_arrived_.notify_all();
}

void AdjustGraspServer::reconfigure(AdjustGraspConfig& c, uint32_t) {
  SearchParams s;
  s.grid_size = c.grid_size;
  s.grid_cell = c.grid_cell;
  s.rotation_offset = c.rotation_offset;
  s.coarse_steps = c.coarse_steps;
  s.deep_candidates = c.deep_candidates;
  s.deep_every_start_yaw = c.deep_every_start_yaw;
  s.max_deep_steps = c.max_deep_steps;
  s.translation_step = c.translation_step;
  s.rotation_step = c.rotation_step;
  s.min_space_points = static_cast<unsigned>(c.min_space_points);
  s.max_collision_points = static_cast<unsigned>(c.max_collision_points);
  s.recentre = c.recentre;
  s.recentre_radius = c.recentre_radius;
  s.recentre_depth = c.recentre_depth;
  s.recentre_height = c.recentre_height;
  s.recentre_max_shift = c.recentre_max_shift;
  s.max_advance = c.max_advance;
  s.advance_step = c.advance_step;
  s.advance_into_target = c.advance_into_target;
  s.face_yaws = c.face_yaws;
  s.face_radius = c.face_radius;
  s.max_outside_region = c.max_outside_region;
  s.max_approach_turn = c.max_approach_turn;
  s.viable_fallback = c.viable_fallback;
  const std::string problem = validate(s);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!problem.empty()) {
    ROS_ERROR("grasp_adjust: rejected search parameters (%s); keeping the previous ones", problem.c_str());
    return;
  }
  search_params_ = s;
  eval_params_.weights.w = {c.w_point_cost,      c.w_normals,          c.w_symmetry,     c.w_centroid_error,
                            c.w_collision_count, c.w_translation_cost, c.w_rotation_cost};
  prepare_params_.voxel_size = c.voxel_size;
  prepare_params_.table_margin = c.table_margin;
  max_cloud_age_ = c.max_cloud_age;
}

void AdjustGraspServer::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (recent_clouds_.empty()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no cloud received on " + cloud_sub_.getTopic());
  } else {
    const double age = (ros::Time::now() - recent_clouds_.back()->header.stamp).toSec();
    if (age > max_cloud_age_) {
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "latest cloud is stale (%.1f s old)", age);
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "ready");
    }
    stat.add("cloud age (s)", age);
    const double span = (ros::Time::now() - first_cloud_time_).toSec();
    stat.add("cloud rate (Hz)", span > 0 ? (clouds_received_ - 1) / span : 0.0);
  }
  stat.add("clouds received", clouds_received_);
  stat.add("goals done", goals_done_);
  stat.add("last search time (s)", last_search_time_);
}

AdjustGraspServer::Job AdjustGraspServer::run(const geometry_msgs::PoseStamped& pose_msg,
                                              const sensor_msgs::PointCloud2& goal_cloud, const ros::Time& cloud_stamp,
                                              SearchMode mode, bool has_table, double table_height,
                                              const ProgressCallback& progress, const Limits& limits) {
  Job job;
  auto fail = [&job](int32_t code, const std::string& message) {
    job.code = code;
    job.message = message;
    return std::move(job);
  };
  SearchParams search_params;
  PrepareParams prepare_params;
  EvaluationParams eval_params;
  double max_age;
  sensor_msgs::PointCloud2ConstPtr cloud;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    search_params = search_params_;
    prepare_params = prepare_params_;
    eval_params = eval_params_;
    max_age = max_cloud_age_;
    if (!recent_clouds_.empty()) cloud = recent_clouds_.back();
    if (!cloud_stamp.isZero() && goal_cloud.width * goal_cloud.height == 0) {
      // The client's subscription and ours deliver the same message on different threads: wait (tf_timeout at
      // most) for ours to catch up.
      const auto stamped = [&]() {
        for (const auto& c : recent_clouds_)
          if (c->header.stamp == cloud_stamp) return c;
        return sensor_msgs::PointCloud2ConstPtr();
      };
      cloud_arrived_.wait_for(lock, std::chrono::duration<double>(tf_timeout_), [&]() { return !!stamped(); });
      cloud = stamped();
    }
  }
  job.have_cloud = ros::WallTime::now();
  Eigen::Isometry3d pose_in;
  const std::string pose_problem = poseFromMsg(pose_msg.pose, pose_in);
  if (!pose_problem.empty()) return fail(AdjustGraspResult::INVALID_POSE, "intended pose: " + pose_problem);
  if (has_table && !std::isfinite(table_height))
    return fail(AdjustGraspResult::INVALID_GOAL, "table_height is not finite");
  // Infinite ends are the unbounded search; finite ones must lie within a turn either way.
  const auto bad_end = [](double yaw) { return std::isnan(yaw) || (std::isfinite(yaw) && std::abs(yaw) > M_PI); };
  if (bad_end(limits.min_yaw) || bad_end(limits.max_yaw) || !(limits.min_yaw <= limits.max_yaw))
    return fail(AdjustGraspResult::INVALID_GOAL, "yaw window [" + std::to_string(limits.min_yaw) + ", " +
                                                     std::to_string(limits.max_yaw) +
                                                     "] rad: need min_yaw <= max_yaw, both in [-pi, pi]");
  search_params.min_yaw = limits.min_yaw;
  search_params.max_yaw = limits.max_yaw;
  if (limits.has_target && !(limits.target.min().allFinite() && limits.target.max().allFinite() &&
                             (limits.target.min().array() <= limits.target.max().array()).all())) {
    std::ostringstream m;
    m << "target region [" << limits.target.min().transpose() << "] to [" << limits.target.max().transpose()
      << "]: need finite corners, target_min <= target_max on every axis";
    return fail(AdjustGraspResult::INVALID_GOAL, m.str());
  }

  if (goal_cloud.width * goal_cloud.height > 0) {
    // The goal's cloud is only read here; an aliasing pointer with a no-op deleter avoids copying it.
    cloud = sensor_msgs::PointCloud2ConstPtr(&goal_cloud, [](const sensor_msgs::PointCloud2*) {});
  } else if (!cloud && !cloud_stamp.isZero()) {
    return fail(AdjustGraspResult::NO_CLOUD, "no cloud stamped " + std::to_string(cloud_stamp.toSec()) +
                                                 " among the last " + std::to_string(kRecentClouds) + " received on " +
                                                 cloud_sub_.getTopic() + "; send the cloud in the goal instead");
  } else if (!cloud) {
    return fail(AdjustGraspResult::NO_CLOUD,
                "no cloud in the goal and none received on " + cloud_sub_.getTopic() + "; is the camera running?");
  } else {
    const double age = (ros::Time::now() - cloud->header.stamp).toSec();
    if (age > max_age) {
      return fail(AdjustGraspResult::STALE_CLOUD, "latest cloud on " + cloud_sub_.getTopic() + " is " +
                                                      std::to_string(age) + " s old (max_cloud_age " +
                                                      std::to_string(max_age) + " s)");
    }
  }
  if (!hasXyzFields(*cloud) || cloud->data.size() < static_cast<size_t>(cloud->row_step) * cloud->height) {
    return fail(AdjustGraspResult::INVALID_GOAL, "cloud has no float32 x, y, z fields or its data is truncated");
  }

  Eigen::Isometry3d world_from_sensor, world_from_pose_frame;
  try {
    world_from_sensor = tf2::transformToEigen(tf_buffer_.lookupTransform(
        working_frame_, cloud->header.frame_id, cloud->header.stamp, ros::Duration(tf_timeout_)));
    world_from_pose_frame = tf2::transformToEigen(tf_buffer_.lookupTransform(
        working_frame_, pose_msg.header.frame_id, pose_msg.header.stamp, ros::Duration(tf_timeout_)));
  } catch (const tf2::TransformException& e) {
    return fail(AdjustGraspResult::TF_ERROR,
                std::string("cannot transform to working frame '") + working_frame_ + "': " + e.what());
  }

  job.have_tf = ros::WallTime::now();
  // One buffer per thread (goals and score_grasp run on their own): clouds of one size reuse its memory.
  thread_local pcl::PointCloud<pcl::PointXYZ> sensor_cloud;
  xyzFromMsg(*cloud, &sensor_cloud);
  if (!self_frame_.empty()) {
    // The hand's own fingers in the gripper camera's view are not objects (see removeHandPoints).
    try {
      const Eigen::Isometry3d gripper_from_sensor = tf2::transformToEigen(tf_buffer_.lookupTransform(
          self_frame_, cloud->header.frame_id, cloud->header.stamp, ros::Duration(tf_timeout_)));
      if (removeHandPoints(sensor_cloud, model_, gripper_from_sensor.cast<float>(), static_cast<float>(self_padding_)) >
          0)
        sensor_cloud.is_dense = false;
    } catch (const tf2::TransformException& e) {
      return fail(AdjustGraspResult::TF_ERROR, "cannot transform the cloud to ~self_frame '" + self_frame_ +
                                                   "' (empty disables the hand filter): " + e.what());
    }
  }
  size_t finite = 0;
  for (const auto& p : sensor_cloud) finite += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  if (finite == 0) {
    return fail(AdjustGraspResult::EMPTY_CLOUD,
                "cloud has no finite points (" + std::to_string(sensor_cloud.size()) + " points, all NaN or empty)");
  }

  job.converted = ros::WallTime::now();
  // The cloud cropped to what a search from a frame can reach, and a search there: once, or twice when re-centred.
  const auto crop = [&](const PoseFrame& f) {
    return prepareCloud(sensor_cloud, world_from_sensor.cast<float>(), prepare_params, has_table, table_height,
                        searchRegion(mode, f, model_, search_params));
  };
  const auto searchIn = [&](const PreparedCloud::Ptr& c, const PoseFrame& f, std::unique_ptr<GraspEvaluator>* ev) {
    *ev = std::make_unique<GraspEvaluator>(model_, c, f, eval_params);
    return search(**ev, mode, search_params, progress);
  };
  if (limits.has_target) {
    // The box bounding the region's corners in the working frame (the same box when the frames share their axes).
    search_params.pivot_region.setEmpty();
    for (int corner = 0; corner < 8; ++corner)
      search_params.pivot_region.extend(world_from_pose_frame *
                                        limits.target.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  const PoseFrame frame(world_from_pose_frame * pose_in, model_.box(BoxId::kTarget).centre().cast<double>());
  const PreparedCloud::Ptr prepared = crop(frame);
  job.prepared = ros::WallTime::now();
  if (prepared->empty()) {
    const PrepareStats& st = prepared->stats();
    return fail(AdjustGraspResult::EMPTY_CLOUD,
                "no points near the intended grasp: " + std::to_string(st.finite_points) + " finite, " +
                    std::to_string(st.above_table) + " above the table, " + std::to_string(st.in_region) +
                    " within reach of the search, " + std::to_string(st.outliers) +
                    " of them isolated; check the pose, the table height and the cloud frame");
  }
  job.outcome = searchIn(prepared, frame, &job.evaluator);
  if (job.outcome.cancelled) return fail(AdjustGraspResult::PREEMPTED, "preempted");
  const auto viable = [&mode](const SearchOutcome& o) {
    return !o.results.empty() && (mode == SearchMode::kSinglePose || o.results.front().viable);
  };
  // A result that no descent reached (SearchParams::viable_fallback) is kept only if re-centring finds no better.
  const auto descended = [&viable](const SearchOutcome& o) { return viable(o) && !o.fallback; };
  std::string recentred;
  Eigen::Isometry3d moved;
  if (!descended(job.outcome) && mode == SearchMode::kGlobal && search_params.recentre &&
      recentredIntended(*prepared, frame, search_params, &moved)) {
    // Once more on a grid centred on the nearest object; its own crop, so the search stays exact there.
    const PoseFrame moved_frame(moved, frame.pivotG());
    const double shift = (moved.translation() - frame.intended().translation()).norm();
    std::unique_ptr<GraspEvaluator> evaluator;
    SearchOutcome second = searchIn(crop(moved_frame), moved_frame, &evaluator);
    if (second.cancelled) return fail(AdjustGraspResult::PREEMPTED, "preempted");
    recentred = "; the grid re-centred " + std::to_string(static_cast<int>(std::lround(shift * 1000))) +
                " mm away on the nearest object found nothing either";
    if (descended(second) || (viable(second) && !viable(job.outcome))) {
      ROS_INFO("grasp_adjust: no viable grasp on the first grid; re-centred %.0f mm away on the nearest object%s",
               shift * 1e3, second.fallback ? " (a pose scored on the way: no descent ended viable)" : "");
      second.evaluations += job.outcome.evaluations;
      job.outcome = std::move(second);
      job.evaluator = std::move(evaluator);
      return job;
    }
  }
  if (viable(job.outcome) && job.outcome.fallback) {
    ROS_INFO("grasp_adjust: no descent ended viable; the result is the best viable pose scored on the way (cost %.3f)",
             job.outcome.results.front().cost);
  }
  if (!viable(job.outcome)) {
    return fail(
        AdjustGraspResult::NO_VIABLE_GRASP,
        "no viable grasp: " + std::to_string(job.outcome.candidates_touching) + " of " +
            std::to_string(job.outcome.candidates) + " start poses touch the cloud (" +
            std::to_string(prepared->size()) +
            " points within reach), and no descent ended with points in the hand and no collision" +
            (limits.has_target ? " with its grasp point and most points between its fingers in the target region"
                               : "") +
            (job.outcome.outside_region > 0
                 ? " (" + std::to_string(job.outcome.outside_region) +
                       " descents ended on grasps holding too many points outside the target region: "
                       "max_outside_region)"
                 : "") +
            recentred);
  }
  return job;
}

void AdjustGraspServer::publishVisuals(const Job& job, const ros::Time& stamp) {
  std::vector<GraspResult> shown = job.outcome.results;
  if (shown.size() > static_cast<size_t>(std::max(0, max_markers_))) shown.resize(std::max(0, max_markers_));
  marker_pub_.publish(resultMarkers(model_, shown, working_frame_, stamp));
  if (debug_cloud_pub_.getNumSubscribers() > 0 && job.evaluator && !shown.empty()) {
    debug_cloud_pub_.publish(boxPointsCloud(*job.evaluator, shown.front().offset, working_frame_, stamp));
  }
}

void AdjustGraspServer::execute(const AdjustGraspGoalConstPtr& goal) {
  const ros::WallTime start = ros::WallTime::now();
  AdjustGraspResult result;
  if (goal->mode > AdjustGraspGoal::SINGLE_POSE) {
    result.error_code = AdjustGraspResult::INVALID_GOAL;
    result.error_message =
        "unknown mode " + std::to_string(goal->mode) + " (GLOBAL_SEARCH 0, LOCAL_SEARCH 1, SINGLE_POSE 2)";
    action_server_.setAborted(result, result.error_message);
    return;
  }
  AdjustGraspFeedback feedback;
  feedback.best_cost = std::numeric_limits<double>::quiet_NaN();
  feedback.stage = AdjustGraspFeedback::STAGE_PREPARING;
  action_server_.publishFeedback(feedback);
  ros::WallTime last_feedback = start;
  auto progress = [&](const SearchProgress& p) {
    if (action_server_.isPreemptRequested() || !ros::ok()) return false;
    const ros::WallTime now = ros::WallTime::now();
    if ((now - last_feedback).toSec() > 0.05) {  // feedback at most 20 Hz; preemption is checked every step
      feedback.stage = static_cast<uint8_t>(p.stage);
      feedback.poses_evaluated = static_cast<uint32_t>(p.evaluations);
      feedback.best_cost = p.best_cost;
      action_server_.publishFeedback(feedback);
      last_feedback = now;
    }
    return true;
  };
  Limits limits;
  if (goal->limit_yaw) {
    limits.min_yaw = goal->min_yaw;
    limits.max_yaw = goal->max_yaw;
  }
  limits.has_target = goal->has_target_region;
  const auto& lo = goal->target_min;
  const auto& hi = goal->target_max;
  limits.target = Eigen::AlignedBox3d(Eigen::Vector3d(lo.x, lo.y, lo.z), Eigen::Vector3d(hi.x, hi.y, hi.z));
  Job job = run(goal->intended_pose, goal->cloud, goal->cloud_stamp, static_cast<SearchMode>(goal->mode),
                goal->has_table, goal->table_height, progress, limits);
  const ros::Time stamp = ros::Time::now();
  result.error_code = job.code;
  result.error_message = job.message;
  result.poses_evaluated = static_cast<uint32_t>(job.outcome.evaluations);
  result.search_time = (ros::WallTime::now() - start).toSec();
  result.prepare_time = job.prepared.isZero() ? 0.0 : (job.prepared - start).toSec();
  if (!job.prepared.isZero()) {
    // Where a goal's preparation time goes: the frame-to-grasp latency is mostly this (pick_executive's log line).
    const auto ms = [](const ros::WallTime& a, const ros::WallTime& b) { return (b - a).toSec() * 1e3; };
    ROS_INFO(
        "grasp_adjust: goal prepared in %.1f ms: %.1f for the cloud, %.1f tf, %.1f conversion, %.1f crop and "
        "normals",
        ms(start, job.prepared), ms(start, job.have_cloud), ms(job.have_cloud, job.have_tf),
        ms(job.have_tf, job.converted), ms(job.converted, job.prepared));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_search_time_ = result.search_time;
    ++goals_done_;
  }
  if (job.code == AdjustGraspResult::SUCCESS) {
    std::vector<GraspResult>& r = job.outcome.results;
    if (goal->max_results > 0 && r.size() > goal->max_results) r.resize(goal->max_results);
    for (const GraspResult& g : r) result.grasps.push_back(candidateToMsg(g, g.cost, working_frame_, stamp));
    // The result first: the client's clock runs from its cloud to this result; the visuals are for rviz.
    action_server_.setSucceeded(result);
    publishVisuals(job, stamp);
  } else if (job.code == AdjustGraspResult::PREEMPTED) {
    action_server_.setPreempted(result, job.message);
  } else {
    ROS_WARN_THROTTLE(1.0, "grasp_adjust: goal aborted: %s", job.message.c_str());
    action_server_.setAborted(result, job.message);
  }
}

bool AdjustGraspServer::score(ScoreGrasp::Request& req, ScoreGrasp::Response& res) {
  Job job =
      run(req.pose, req.cloud, ros::Time(), SearchMode::kSinglePose, req.has_table, req.table_height, {}, Limits());
  res.error_code = job.code;
  res.error_message = job.message;
  if (job.code == AdjustGraspResult::SUCCESS) {
    const GraspResult& g = job.outcome.results.front();
    res.grasp = candidateToMsg(g, g.cost, working_frame_, ros::Time::now());
    publishVisuals(job, ros::Time::now());
  } else {
    ROS_WARN_THROTTLE(1.0, "grasp_adjust: score_grasp failed: %s", job.message.c_str());
  }
  return true;  // errors travel in the response, so callers see the message
}

}  // namespace grasp_adjust
