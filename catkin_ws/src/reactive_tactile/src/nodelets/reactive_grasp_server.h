/**
 * @file reactive_grasp_server.h
 * @brief ROS layer of the reactive grasp: the `reactive_grasp` action (reactive_tactile/ReactiveGrasp) and the
 * services `compliant_close` and `adjust_grasp_contacts`, running the ROS-free ReactiveGrasp on an
 * ActionHandMotion and a RosTouchSource.
 */
#pragma once

#include "action_motion.h"
#include "reactive_tactile/AdjustGraspContacts.h"
#include "reactive_tactile/CompliantClose.h"
#include "reactive_tactile/ReactiveGraspAction.h"
#include "reactive_tactile/reactive_grasp.h"
#include "ros_touch_source.h"

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

namespace reactive_tactile {

/// Reads every ReactiveParams field from @p pnh (names as in config/reactive_grasp.yaml), keeping the defaults for
/// the absent ones; logs the ones of the wrong type.
ReactiveParams loadReactiveParams(const ros::NodeHandle& pnh);

/**
 * @brief Serves the reactive grasp.
 *
 * Interfaces (relative to the node's namespace unless private):
 *  - action `reactive_grasp` (ReactiveGrasp): one goal at a time; a new goal preempts the running one between two
 *    motions. Goals are checked before anything moves (INVALID_GOAL): finite pose, a quaternion within 1 % of unit
 *    length (normalised with a warning, further off rejected), a frame tf can transform to the world frame;
 *    approach_distance 0 means ~default_approach_distance, gripper_opening 0 means ~max_gap. The result tells the
 *    truth: success only with an object between both pads.
 *  - services `compliant_close` (CompliantClose) and `adjust_grasp_contacts` (AdjustGraspContacts) from the
 *    current hand pose; refused while a goal runs.
 *  - subscribes to `pressure` (PressureState); motion through ActionHandMotion (`move_gripper`,
 *    `gripper_command`, tf, `joint_states`).
 *
 * actionlib's SimpleActionServer cancels a goal stamped before the previous one: clients under use_sim_time must
 * not send goals before they have received /clock (their stamps would be 0).
 */
class ReactiveGraspServer {
 public:
  ReactiveGraspServer(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~ReactiveGraspServer();

 private:
  void execute(const ReactiveGraspGoalConstPtr& goal);
  bool onCompliantClose(CompliantClose::Request& req, CompliantClose::Response& res);
  bool onAdjust(AdjustGraspContacts::Request& req, AdjustGraspContacts::Response& res);
  /// Empty, or why @p goal cannot be run; fills @p out in the world frame.
  std::string convertGoal(const ReactiveGraspGoal& goal, ReactiveGoal* out);
  geometry_msgs::PoseStamped toPoseStamped(const Eigen::Isometry3d& pose) const;

  ros::NodeHandle nh_, pnh_;
  ReactiveParams params_;
  double default_approach_distance_ = 0.1;
  std::unique_ptr<ActionHandMotion> motion_;
  std::unique_ptr<RosTouchSource> touch_;
  std::mutex grasp_mutex_;  // one state machine call at a time (action or service)
  ReactiveGrasp grasp_;
  std::unique_ptr<actionlib::SimpleActionServer<ReactiveGraspAction>> server_;
  ros::ServiceServer close_srv_, adjust_srv_;
};

}  // namespace reactive_tactile
