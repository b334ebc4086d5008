#include "grasp_panel.h"

#include <tf2_eigen/tf2_eigen.h>
#include <pluginlib/class_list_macros.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <cstdio>
#include <string>

namespace grasp_rviz {

namespace {

QString adjustText(const grasp_adjust::AdjustGraspResult& r, const std::string& state) {
  char head[160];
  std::snprintf(head, sizeof(head), "%s, code %d, %zu grasps, %u poses in %.0f ms", state.c_str(), r.error_code,
                r.grasps.size(), r.poses_evaluated, 1e3 * r.search_time);
  QString text(head);
  if (!r.error_message.empty()) text += "\n" + QString::fromStdString(r.error_message);
  if (!r.grasps.empty()) {
    const auto& g = r.grasps.front();
    const auto& f = g.features;
    char body[400];
    std::snprintf(body, sizeof(body),
                  "\nbest cost %.3f, opening %.3f m\npoints %.2f normals %.2f symmetry %.2f\ncentroid %.3f m "
                  "collisions %.0f\ntranslation %.4f m2 rotation %.3f\ntarget %u space %u collision %u points",
                  g.cost, g.gripper_opening, f.point_cost, f.normals, f.symmetry, f.centroid_error, f.collision_count,
                  f.translation_cost, f.rotation_cost, f.target_points, f.space_points, f.collision_points);
    text += body;
  }
  return text;
}

QString pickupText(const pick_executive::PickupResult& r, const std::string& state) {
  QString text = QString::fromStdString(state) + (r.success ? ": SUCCESS" : ", code " + QString::number(r.error_code));
  if (!r.error_message.empty()) text += "\n" + QString::fromStdString(r.error_message);
  for (size_t i = 0; i < r.phase_times.size() && i < r.phase_names.size(); ++i) {
    text += QString("\n  %1 %2 s").arg(QString::fromStdString(r.phase_names[i])).arg(r.phase_times[i], 0, 'f', 2);
  }
  return text;
}

}  // namespace

GraspPanel::GraspPanel(QWidget* parent) : rviz::Panel(parent) {
  auto* layout = new QVBoxLayout;
  auto* names = new QFormLayout;
  adjust_name_ = new QLineEdit("adjust_grasp");
  pickup_name_ = new QLineEdit("pickup");
  pose_topic_ = new QLineEdit("grasp_tester/pose");
  names->addRow("adjust action", adjust_name_);
  names->addRow("pickup action", pickup_name_);
  names->addRow("marker pose", pose_topic_);
  layout->addLayout(names);
  pose_label_ = new QLabel("marker: no pose yet");
  layout->addWidget(pose_label_);

  auto* adjust_box = new QGroupBox("grasp_adjust");
  auto* adjust_layout = new QVBoxLayout;
  auto* adjust_row = new QHBoxLayout;
  mode_ = new QComboBox;
  mode_->addItem("global search", grasp_adjust::AdjustGraspGoal::GLOBAL_SEARCH);
  mode_->addItem("local adjust", grasp_adjust::AdjustGraspGoal::LOCAL_SEARCH);
  mode_->addItem("score pose", grasp_adjust::AdjustGraspGoal::SINGLE_POSE);
  adjust_button_ = new QPushButton("Send at marker");
  adjust_row->addWidget(mode_);
  adjust_row->addWidget(adjust_button_);
  adjust_layout->addLayout(adjust_row);
  adjust_label_ = new QLabel("no result yet");
  adjust_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  adjust_layout->addWidget(adjust_label_);
  adjust_box->setLayout(adjust_layout);
  layout->addWidget(adjust_box);

  auto* pickup_box = new QGroupBox("pickup");
  auto* pickup_layout = new QVBoxLayout;
  auto* pickup_row = new QHBoxLayout;
  pregrasp_ = new QComboBox;
  pregrasp_->addItem("top", pick_executive::PickupGoal::TOP);
  pregrasp_->addItem("side", pick_executive::PickupGoal::SIDE);
  pregrasp_->addItem("marker", pick_executive::PickupGoal::GIVEN);
  use_global_ = new QCheckBox("global");
  use_global_->setChecked(true);
  use_reactive_ = new QCheckBox("reactive");
  use_reactive_->setChecked(true);
  pickup_button_ = new QPushButton("Pick up");
  auto* cancel_button = new QPushButton("Cancel");
  pickup_row->addWidget(pregrasp_);
  pickup_row->addWidget(use_global_);
  pickup_row->addWidget(use_reactive_);
  pickup_row->addWidget(pickup_button_);
  pickup_row->addWidget(cancel_button);
  pickup_layout->addLayout(pickup_row);
  pickup_label_ = new QLabel("no result yet");
  pickup_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pickup_layout->addWidget(pickup_label_);
  pickup_box->setLayout(pickup_layout);
  layout->addWidget(pickup_box);
  layout->addStretch();
  setLayout(layout);

  connect(adjust_button_, SIGNAL(clicked()), this, SLOT(sendAdjust()));
  connect(pickup_button_, SIGNAL(clicked()), this, SLOT(sendPickup()));
  connect(cancel_button, SIGNAL(clicked()), this, SLOT(cancel()));
  connect(adjust_name_, SIGNAL(editingFinished()), this, SLOT(reconnect()));
  connect(pickup_name_, SIGNAL(editingFinished()), this, SLOT(reconnect()));
  connect(pose_topic_, SIGNAL(editingFinished()), this, SLOT(reconnect()));
}

void GraspPanel::onInitialize() {
  // Same defaults as the grasp tester and the pick executive (table of pr2_sim_bullet's scenes, pregrasp backoff).
  nh_.param("grasp_tester/table_height", table_height_, table_height_);
  nh_.param("grasp_tester/pregrasp_backoff", pregrasp_backoff_, pregrasp_backoff_);
  reconnect();
}

void GraspPanel::reconnect() {
  // rviz spins the global queue in its GUI thread: no spin threads, so every callback may touch the widgets.
  adjust_client_ = std::make_unique<actionlib::SimpleActionClient<grasp_adjust::AdjustGraspAction>>(
      nh_, adjust_name_->text().toStdString(), false);
  pickup_client_ = std::make_unique<actionlib::SimpleActionClient<pick_executive::PickupAction>>(
      nh_, pickup_name_->text().toStdString(), false);
  pose_sub_ = nh_.subscribe(pose_topic_->text().toStdString(), 1, &GraspPanel::onPose, this);
  adjust_sub_ = nh_.subscribe(adjust_name_->text().toStdString() + "/result", 1, &GraspPanel::onAdjustResult, this);
  pickup_sub_ = nh_.subscribe(pickup_name_->text().toStdString() + "/result", 1, &GraspPanel::onPickupResult, this);
  Q_EMIT configChanged();
}

void GraspPanel::onPose(const geometry_msgs::PoseStampedConstPtr& msg) {
  pose_ = *msg;
  pose_label_->setText(QString("marker: %1 (%2, %3, %4)")
                           .arg(QString::fromStdString(msg->header.frame_id))
                           .arg(msg->pose.position.x, 0, 'f', 3)
                           .arg(msg->pose.position.y, 0, 'f', 3)
                           .arg(msg->pose.position.z, 0, 'f', 3));
}

void GraspPanel::sendAdjust() {
  if (pose_.header.frame_id.empty()) return adjust_label_->setText("no marker pose yet: is grasp_tester running?");
  if (!adjust_client_->isServerConnected()) return adjust_label_->setText("no adjust_grasp action server");
  grasp_adjust::AdjustGraspGoal goal;
  goal.intended_pose = pose_;
  goal.intended_pose.header.stamp = ros::Time(0);
  goal.mode = static_cast<uint8_t>(mode_->currentData().toInt());
  goal.has_table = true;
  goal.table_height = table_height_;
  adjust_client_->sendGoal(goal);
  adjust_label_->setText("running " + mode_->currentText() + " ...");
}

void GraspPanel::sendPickup() {
  if (!pickup_client_->isServerConnected()) return pickup_label_->setText("no pickup action server");
  pick_executive::PickupGoal goal;
  goal.pregrasp = static_cast<uint8_t>(pregrasp_->currentData().toInt());
  if (goal.pregrasp == pick_executive::PickupGoal::GIVEN) {
    if (pose_.header.frame_id.empty()) return pickup_label_->setText("no marker pose yet: is grasp_tester running?");
    Eigen::Isometry3d grasp;
    tf2::fromMsg(pose_.pose, grasp);
    goal.given_pregrasp.header.frame_id = pose_.header.frame_id;
    goal.given_pregrasp.header.stamp = ros::Time::now();
    goal.given_pregrasp.pose = tf2::toMsg(Eigen::Isometry3d(grasp * Eigen::Translation3d(-pregrasp_backoff_, 0, 0)));
  }
  goal.use_global = use_global_->isChecked();
  goal.use_reactive = use_reactive_->isChecked();
  pickup_client_->sendGoal(goal);
  pickup_label_->setText("running pickup (" + pregrasp_->currentText() + ") ...");
}

void GraspPanel::cancel() {
  if (adjust_client_) adjust_client_->cancelAllGoals();
  if (pickup_client_) pickup_client_->cancelAllGoals();
}

void GraspPanel::onAdjustResult(const grasp_adjust::AdjustGraspActionResultConstPtr& msg) {
  adjust_label_->setText(adjustText(msg->result, msg->status.status == actionlib_msgs::GoalStatus::SUCCEEDED
                                                     ? "succeeded"
                                                     : "ended (status " + std::to_string(msg->status.status) + ")"));
}

void GraspPanel::onPickupResult(const pick_executive::PickupActionResultConstPtr& msg) {
  pickup_label_->setText(pickupText(msg->result, msg->status.status == actionlib_msgs::GoalStatus::SUCCEEDED
                                                     ? "succeeded"
                                                     : "ended (status " + std::to_string(msg->status.status) + ")"));
}

void GraspPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString v;
  if (config.mapGetString("adjust_action", &v)) adjust_name_->setText(v);
  if (config.mapGetString("pickup_action", &v)) pickup_name_->setText(v);
  if (config.mapGetString("pose_topic", &v)) pose_topic_->setText(v);
  reconnect();
}

void GraspPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("adjust_action", adjust_name_->text());
  config.mapSetValue("pickup_action", pickup_name_->text());
  config.mapSetValue("pose_topic", pose_topic_->text());
}

}  // namespace grasp_rviz

PLUGINLIB_EXPORT_CLASS(grasp_rviz::GraspPanel, rviz::Panel)
