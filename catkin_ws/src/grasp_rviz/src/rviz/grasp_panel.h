/**
 * @file grasp_panel.h
 * @brief rviz panel: send grasp-adjust and pickup goals, show the last results.
 */
#pragma once

#ifndef Q_MOC_RUN
#include "grasp_adjust/AdjustGraspAction.h"
#include "pick_executive/PickupAction.h"

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <rviz/panel.h>

#include <memory>
#endif

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace grasp_rviz {

/**
 * @brief Sends grasp_adjust's AdjustGrasp goals (intended pose: the grasp tester's marker, `grasp_tester/pose`) and
 * pick_executive's Pickup goals (top, side, or the marker's pose as the grasp), and shows the last result of each
 * action, whoever sent the goal (it listens on the actions' result topics): status, cost, per-feature values,
 * timings. Action names and the pose topic are saved in the rviz config.
 */
class GraspPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit GraspPanel(QWidget* parent = nullptr);

  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private Q_SLOTS:
  void sendAdjust();
  void sendPickup();
  void cancel();
  void reconnect();

 private:
  void onPose(const geometry_msgs::PoseStampedConstPtr& msg);
  void onAdjustResult(const grasp_adjust::AdjustGraspActionResultConstPtr& msg);
  void onPickupResult(const pick_executive::PickupActionResultConstPtr& msg);

  QLineEdit* adjust_name_;
  QLineEdit* pickup_name_;
  QLineEdit* pose_topic_;
  QComboBox* mode_;
  QComboBox* pregrasp_;
  QCheckBox* use_global_;
  QCheckBox* use_reactive_;
  QPushButton* adjust_button_;
  QPushButton* pickup_button_;
  QLabel* pose_label_;
  QLabel* adjust_label_;
  QLabel* pickup_label_;

  ros::NodeHandle nh_;
  ros::Subscriber pose_sub_, adjust_sub_, pickup_sub_;
  std::unique_ptr<actionlib::SimpleActionClient<grasp_adjust::AdjustGraspAction>> adjust_client_;
  std::unique_ptr<actionlib::SimpleActionClient<pick_executive::PickupAction>> pickup_client_;
  geometry_msgs::PoseStamped pose_;
  double table_height_ = 0.75;
  double pregrasp_backoff_ = 0.10;
};

}  // namespace grasp_rviz
