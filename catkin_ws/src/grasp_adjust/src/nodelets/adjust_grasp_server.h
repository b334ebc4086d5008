/**
 * @file adjust_grasp_server.h
 * @brief ROS layer of grasp_adjust: AdjustGrasp action, ScoreGrasp service, markers, diagnostics.
 */
#pragma once

#include "grasp_adjust/AdjustGraspAction.h"
#include "grasp_adjust/AdjustGraspConfig.h"
#include "grasp_adjust/ScoreGrasp.h"
#include "grasp_adjust/grasp_search.h"

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <condition_variable>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>

namespace grasp_adjust {

/**
 * @brief Serves grasp adjustment on the latest cloud of `cloud_in` (or the goal's own cloud).
 *
 * Topics (relative to nh): sub `cloud_in`; action `adjust_grasp`; service `score_grasp`; pub `~markers`,
 * `~debug_cloud`. The cloud subscription is not lazy: goals need the latest cloud at once, so it is kept as a
 * ConstPtr (no copy) from start-up.
 */
class AdjustGraspServer {
 public:
  AdjustGraspServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  /// Outcome of the shared goal/service path: an error code of AdjustGraspResult and the search outcome.
  struct Job {
    int32_t code = AdjustGraspResult::SUCCESS;
    std::string message;
    SearchOutcome outcome;
    std::unique_ptr<GraspEvaluator> evaluator;
    ros::WallTime prepared;  ///< when the first crop was ready (zero if the goal failed before)
    /// When the cloud was in hand, its transforms found, and its points converted (zero if the goal failed before):
    /// the parts of the preparation time, logged per goal.
    ros::WallTime have_cloud, have_tf, converted;
  };

  void cloudCallback(const sensor_msgs::PointCloud2ConstPtr& cloud);
  void execute(const AdjustGraspGoalConstPtr& goal);
  bool score(ScoreGrasp::Request& req, ScoreGrasp::Response& res);
  void reconfigure(AdjustGraspConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  /// What a goal narrows of the node's SearchParams, for its own search only (AdjustGrasp.action).
  struct Limits {
    double min_yaw = -std::numeric_limits<double>::infinity();  ///< rad, limit_yaw's window
    double max_yaw = std::numeric_limits<double>::infinity();
    bool has_target = false;     ///< has_target_region
    Eigen::AlignedBox3d target;  ///< target_min, target_max in the intended pose's frame
  };

  /// Validates input, transforms, prepares and searches. @p progress may be empty.
  /// An empty @p goal_cloud means a received one: stamped @p cloud_stamp if that is non-zero, else the latest.
  Job run(const geometry_msgs::PoseStamped& pose, const sensor_msgs::PointCloud2& goal_cloud,
          const ros::Time& cloud_stamp, SearchMode mode, bool has_table, double table_height,
          const ProgressCallback& progress, const Limits& limits);
  void publishVisuals(const Job& job, const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber cloud_sub_;
  ros::Publisher marker_pub_, debug_cloud_pub_;
  ros::ServiceServer score_srv_;
  ros::Timer diag_timer_;
  actionlib::SimpleActionServer<AdjustGraspAction> action_server_;
  dynamic_reconfigure::Server<AdjustGraspConfig> reconfigure_server_;
  diagnostic_updater::Updater diagnostics_;

  std::string working_frame_;
  double tf_timeout_ = 0.2;
  std::string self_frame_;      // frame G of the hand whose own points are removed (empty: none)
  double self_padding_ = 0.01;  // m grown on its palm and finger boxes
  int max_markers_ = 5;
  GripperModel model_;

  std::mutex mutex_;  // guards the parameters and the recent clouds below
  SearchParams search_params_;
  PrepareParams prepare_params_;
  EvaluationParams eval_params_;
  double max_cloud_age_ = 2.0;
  /// The last kRecentClouds received, oldest first: a goal may name one by stamp (the newest may already have replaced
  /// the one its client holds).
  static constexpr size_t kRecentClouds = 4;
  std::deque<sensor_msgs::PointCloud2ConstPtr> recent_clouds_;
  std::condition_variable cloud_arrived_;  // a goal naming a stamp may come before our own callback had the cloud
  size_t clouds_received_ = 0;
  ros::Time first_cloud_time_;
  double last_search_time_ = 0;
  size_t goals_done_ = 0;
};

}  // namespace grasp_adjust
