/**
 * @file action_motion.h
 * @brief HandMotion backend on two actions: reactive_tactile/MoveGripper (Cartesian moves of the gripper frame G)
 * and reactive_tactile/GripperCommand (finger gap), with the hand pose from tf2 and the gap from joint_states.
 *
 * One implementation per backend. This one serves pr2_sim_bullet (its `move_gripper` and `gripper_command`
 * actions) and any robot that offers the same two actions. A robot with other interfaces (e.g. a Cartesian
 * controller topic and control_msgs/GripperCommand) gets its own class implementing reactive_tactile::HandMotion
 * (reactive_grasp.h); what the state machine relies on is:
 *  - every call blocks until the motion has ended (or failed), and returns within a bounded time;
 *  - moveHand() reports kContact when stop_on_contact is set and the contact force on the hand exceeds the given
 *    limit, kBlocked when the hand cannot make progress, kFailed only for errors (the grasp then aborts with
 *    MOTION_FAILED);
 *  - commandGripper() never squeezes harder than max_effort;
 *  - handPose() and gripperGap() are the current state (not the last command), in the world frame of the goal.
 */
#pragma once

#include "reactive_tactile/GripperCommandAction.h"
#include "reactive_tactile/MoveGripperAction.h"
#include "reactive_tactile/reactive_grasp.h"

#include <actionlib/client/simple_action_client.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace reactive_tactile {

/// Names and bounds of ActionHandMotion; the ROS parameters of the same names (see config/reactive_grasp.yaml).
struct ActionMotionConfig {
  std::string move_action = "move_gripper";        ///< MoveGripper action (resolved in the node's namespace)
  std::string gripper_action = "gripper_command";  ///< GripperCommand action
  std::string joint_states = "joint_states";       ///< topic with the finger joints
  std::vector<std::string> finger_joints = {"r_gripper_l_finger_joint", "r_gripper_r_finger_joint"};  ///< gap = sum
  std::string world_frame = "world";                  ///< frame of all poses (moves are commanded in it)
  std::string gripper_frame = "r_gripper_palm_link";  ///< frame G
  double server_timeout = 30.0;                       ///< s (wall) to wait for the action servers on the first command
  double move_timeout = 60.0;     ///< s (wall) a move may take before it is cancelled and reported failed
  double gripper_timeout = 30.0;  ///< s (wall) for a gripper command
  double state_timeout = 1.0;     ///< s (wall): joint_states / tf older than this are not used
};

/**
 * @brief HandMotion over MoveGripper and GripperCommand action clients. Its clients, the joint_states subscriber and
 * the tf listener run on their own callback queue and spinner thread, so the blocking calls work from any thread,
 * including a callback of the node that owns it. One call at a time (the state machine is single-threaded).
 */
class ActionHandMotion : public HandMotion {
 public:
  ActionHandMotion(ros::NodeHandle nh, const ActionMotionConfig& config);
  ~ActionHandMotion() override;

  MoveResult moveHand(const Eigen::Isometry3d& target_G_in_world, double speed, bool stop_on_contact,
                      double max_contact_force) override;
  GripperResult commandGripper(double gap, double max_effort) override;
  /// From tf (world -> gripper frame); if tf is older than the last move result, that result's final pose. A pose
  /// of NaNs (and a throttled error) when neither is available.
  Eigen::Isometry3d handPose() override;
  /// Sum of the finger joints from joint_states; without recent joint_states the last GripperCommand result; NaN
  /// (and a throttled error) when neither is known.
  double gripperGap() override;

  const ActionMotionConfig& config() const { return config_; }
  /// The tf buffer (filled by this object's listener), for transforming goals into the world frame.
  tf2_ros::Buffer& tfBuffer() { return tf_buffer_; }

 private:
  using MoveClient = actionlib::SimpleActionClient<MoveGripperAction>;
  using GripperClient = actionlib::SimpleActionClient<GripperCommandAction>;

  void onJointStates(const sensor_msgs::JointStateConstPtr& msg);
  /// Makes @p client on first use and waits (bounded, wall time) for its server; empty or what went wrong.
  template <class Client>
  std::string ensureServer(std::unique_ptr<Client>& client, const std::string& name);
  /// Waits for a done callback until @p timeout (wall s); false on timeout.
  bool waitDone(const bool& done, double timeout);

  ActionMotionConfig config_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;  // our own: the owner may block its queue while we wait for results
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  std::unique_ptr<MoveClient> move_client_;
  std::unique_ptr<GripperClient> gripper_client_;
  ros::Subscriber joints_sub_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::mutex mutex_;
  std::condition_variable done_cv_;
  double joint_gap_ = std::numeric_limits<double>::quiet_NaN();
  ros::WallTime joint_gap_time_;
  double result_gap_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d result_pose_ = Eigen::Isometry3d::Identity();
  ros::Time result_pose_stamp_;
  bool have_result_pose_ = false;
};

}  // namespace reactive_tactile
