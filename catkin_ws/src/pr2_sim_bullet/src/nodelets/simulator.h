#pragma once

#include "pr2_sim_bullet/pressure_model.h"
#include "pr2_sim_bullet/renderer.h"
#include "pr2_sim_bullet/stereo_rig.h"
#include "pr2_sim_bullet/world.h"

#include <actionlib/server/simple_action_server.h>
#include <gripper_stereo_driver/SetProjectorMode.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <pr2_sim_bullet/LoadScene.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace pr2_sim_bullet {

/**
 * @brief The simulator's ROS face. One thread steps the world at its fixed step and publishes, in simulated time:
 * `/clock`, tf (world, base_footprint, palm, fingertips, camera and projector frames, head camera), `joint_states`,
 * `pressure`, and at `~camera_rate` the gripper pair (`gripper_stereo/{left,right}/image_raw` + `camera_info`,
 * identical stamps and, by ROS stereo convention, the left optical frame on both; `gripper_stereo/projector_state`
 * tagging each pair) and the head pair (`head_stereo/...`);
 * ground truth on `.../depth_ground_truth` and `ground_truth/object_poses`. Cameras render only while someone
 * subscribes. Actions `move_gripper` and `gripper_command`; services `load_scene`, `reset`, `set_projector_mode`,
 * `get_object_poses`.
 */
class Simulator {
 public:
  Simulator(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~Simulator();

 private:
  struct CameraPubs {
    ros::Publisher image, info, depth;
  };
  void run();
  void stepOnce();
  void publishTf(const ros::Time& stamp);
  void publishCameras(const ros::Time& stamp);
  void publishPair(const StereoFrame& frame, const std::string& left_frame, const ros::Time& stamp,
                   CameraPubs (&pubs)[2], const CameraModel& camera, double baseline);
  void updateActions();
  /// Simulated time of the published clock (monotonic across scene loads), s.
  double now() const { return time_offset_ + world_->time(); }
  void reload(const SceneDescription& scene);
  void onMoveGoal();
  void onGripperGoal();
  bool onLoadScene(LoadScene::Request& req, LoadScene::Response& res);
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onSetProjector(gripper_stereo_driver::SetProjectorMode::Request& req,
                      gripper_stereo_driver::SetProjectorMode::Response& res);
  bool onGetPoses(GetObjectPoses::Request& req, GetObjectPoses::Response& res);

  ros::NodeHandle nh_, pnh_;
  std::mutex mutex_;  // the world, the rig and the action state
  std::unique_ptr<World> world_;
  SceneDescription scene_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<StereoRig> gripper_rig_;
  PressureModel pressure_;
  CameraModel head_camera_ = CameraModel::headNarrow();
  Eigen::Isometry3d head_left_ = Eigen::Isometry3d::Identity();
  double head_baseline_ = 0.09;
  double camera_rate_ = 10.0, pressure_rate_ = 25.0, tf_rate_ = 50.0, real_time_factor_ = 1.0;
  bool bayer_ = true;
  double noise_sd_ = 2.0;
  RenderParams render_params_;
  double next_camera_ = 0, next_pressure_ = 0, next_tf_ = 0, last_pressure_ = 0, time_offset_ = 0;
  ProjectorMode projector_mode_ = ProjectorMode::kAlternate;
  std::string world_frame_ = "world";

  ros::Publisher clock_pub_, joints_pub_, pressure_pub_, projector_pub_, truth_pub_;
  CameraPubs gripper_pubs_[2], head_pubs_[2];
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::ServiceServer load_srv_, reset_srv_, projector_srv_, poses_srv_;
  std::unique_ptr<actionlib::SimpleActionServer<reactive_tactile::MoveGripperAction>> move_server_;
  std::unique_ptr<actionlib::SimpleActionServer<reactive_tactile::GripperCommandAction>> gripper_server_;
  bool move_active_ = false, gripper_active_ = false;
  double gripper_goal_time_ = 0;

  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace pr2_sim_bullet
