#pragma once

#include "common.h"
#include "gripper_stereo_driver/ProjectorState.h"
#include "gripper_stereo_driver/SetProjectorMode.h"
#include "gripper_stereo_driver/projector_sync.h"
#include "gripper_stereo_driver/stereo_geometry.h"

#include <ros/ros.h>

#include <memory>
#include <mutex>

namespace gripper_stereo_driver {

/// Sets the mode through a SetProjectorMode service (the simulator's `set_projector_mode`, or a robot driver's).
class ServiceProjectorBackend : public ProjectorBackend {
 public:
  ServiceProjectorBackend(ros::NodeHandle nh, const std::string& service, double timeout);
  bool setMode(ProjectorModeValue mode, std::string& error) override;
  std::string description() const override { return "service " + service_; }

 private:
  ros::ServiceClient client_;
  std::string service_;
  double timeout_;
};

/**
 * @brief Sets the projector mode and routes every raw pair by the projector state at its exposure: lit pairs to
 * `textured/{left,right}/{image_raw,camera_info}` (for stereo matching), dark ones to `plain/...` (for people and
 * colour). Inputs `left/image_raw`, `left/camera_info`, `right/image_raw`, `right/camera_info` and, with
 * `~state_source: topic`, `projector_state`; with `~state_source: texture` (a free-running projector without a state
 * stream) frames are classified by texture energy. Output messages are the input ones (zero-copy, never modified).
 * Service `~set_projector_mode`; diagnostics count routed, unmatched, dropped and misclassified frames.
 */
class ProjectorSync {
 public:
  ProjectorSync(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  struct Pair {
    sensor_msgs::ImageConstPtr image[2];
    sensor_msgs::CameraInfoConstPtr info[2];
  };
  struct Outputs {
    ros::Publisher image[2], info[2];
    uint32_t subscribers() const;
  };

  void connect();
  void onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::CameraInfoConstPtr& left_info,
              const sensor_msgs::ImageConstPtr& right, const sensor_msgs::CameraInfoConstPtr& right_info);
  void onState(const ProjectorStateConstPtr& state);
  void route(const Pair& pair, bool lit);
  /// Texture energy of the left image (grey), or a negative value with a throttled error if unreadable.
  double energyOf(const sensor_msgs::Image& image);
  bool onSetMode(SetProjectorMode::Request& req, SetProjectorMode::Response& res);
  bool applyMode(std::string& error);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::mutex connect_mutex_, mutex_;
  bool use_state_topic_ = true;
  bool check_texture_ = false;
  ProjectorModeValue mode_ = ProjectorModeValue::kAlternate;
  bool mode_applied_ = false;
  std::string mode_error_;
  std::unique_ptr<ProjectorBackend> backend_;
  Outputs textured_, plain_;
  SyncedInputs<sensor_msgs::Image, sensor_msgs::CameraInfo, sensor_msgs::Image, sensor_msgs::CameraInfo> inputs_;
  ros::Subscriber state_sub_;
  StateMatcher<Pair> matcher_;
  ProjectorClassifier classifier_;
  ros::Time last_stamp_;
  ros::ServiceServer mode_srv_;
  ros::WallTimer mode_timer_, diagnostics_timer_;
  diagnostic_updater::Updater updater_;
};

}  // namespace gripper_stereo_driver
