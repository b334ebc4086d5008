/**
 * @file grasp_tester.h
 * @brief Interactive-marker grasp tester: drag the gripper model in rviz and ask grasp_adjust (or the pick
 * executive) what it would do there.
 */
#pragma once

#include "grasp_adjust/AdjustGraspAction.h"
#include "grasp_adjust/gripper_model.h"
#include "grasp_rviz/colour_map.h"
#include "pick_executive/PickupAction.h"

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseStamped.h>
#include <interactive_markers/interactive_marker_server.h>
#include <interactive_markers/menu_handler.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <mutex>
#include <string>

namespace grasp_rviz {

/**
 * @brief Serves one 6-DOF interactive marker shaped like grasp_adjust's gripper box model, with a menu:
 * score this pose, local adjust, global search (grasp_adjust's `adjust_grasp` action), move the marker to the
 * chosen grasp, snap the marker onto the cloud, execute the grasp (pick_executive's `pickup` action from the
 * marker's pose backed off by ~pregrasp_backoff), and reset the simulated scene (the simulator's `reset`).
 *
 * Results go to `~results` (MarkerArray): the candidates coloured by cost, the chosen one opaque with its target
 * box, and its feature breakdown as text beside it; failures as red text. The marker's pose is published on
 * `~pose` for the rviz panel. The points inside the boxes are grasp_adjust's own `~debug_cloud`.
 */
class GraspTester {
 public:
  GraspTester(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using MenuFeedback = visualization_msgs::InteractiveMarkerFeedbackConstPtr;
  using AdjustClient = actionlib::SimpleActionClient<grasp_adjust::AdjustGraspAction>;
  using PickupClient = actionlib::SimpleActionClient<pick_executive::PickupAction>;

  void createMarker();
  void onFeedback(const MenuFeedback& fb);
  void adjust(uint8_t mode);
  void onAdjustDone(uint8_t mode, const actionlib::SimpleClientGoalState& state,
                    const grasp_adjust::AdjustGraspResultConstPtr& result);
  void moveToChosen();
  void requestSnap();
  void onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud);
  void execute();
  void onPickupDone(const actionlib::SimpleClientGoalState& state, const pick_executive::PickupResultConstPtr& result);
  void resetScene();
  /// Moves the interactive marker (and ~pose) to @p pose, in the marker's frame.
  void setMarkerPose(const geometry_msgs::Pose& pose);
  /// Red text at the marker: what went wrong (also logged).
  void report(const std::string& text, bool error);
  void publishCandidates(uint8_t mode, const grasp_adjust::AdjustGraspResult& result);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<interactive_markers::InteractiveMarkerServer> server_;
  interactive_markers::MenuHandler menu_;
  interactive_markers::MenuHandler::EntryHandle global_before_execute_ = 0;
  std::unique_ptr<AdjustClient> adjust_client_;
  std::unique_ptr<PickupClient> pickup_client_;
  ros::Publisher results_pub_, pose_pub_;
  ros::Subscriber cloud_sub_;
  ros::ServiceClient reset_client_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  grasp_adjust::GripperModel model_;

  std::mutex mutex_;
  std::string frame_;         ///< the marker's frame (~frame, or the first cloud's)
  geometry_msgs::Pose pose_;  ///< the marker's current pose in frame_
  bool have_marker_ = false;
  bool snap_pending_ = false;
  geometry_msgs::PoseStamped chosen_;  ///< best pose of the last adjust result (empty frame: none)

  // Parameters (documented where they are read).
  double table_height_ = 0.75;
  bool has_table_ = true;
  int max_results_ = 10;
  double pregrasp_backoff_ = 0.10;
  double snap_radius_ = 0.08;
  double lift_height_ = 0.1;
  ColourMap colour_map_ = ColourMap::kViridis;
};

}  // namespace grasp_rviz
