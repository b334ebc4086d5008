// Drives the grasp tester through its interactive-marker feedback topic, as rviz does, against a real grasp_adjust
// server on a synthetic cloud: a local adjust publishes the result markers, a failure is reported, the marker moves
// to the chosen grasp.
#include "grasp_adjust/gripper_model.h"

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>
#include <visualization_msgs/InteractiveMarkerInit.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace {

using visualization_msgs::InteractiveMarkerFeedback;
using visualization_msgs::MarkerArray;

constexpr double kTable = 0.75;
const Eigen::Vector3d kBoxCentre(0.62, 0.01, kTable + 0.05);  // 6 x 4 x 10 cm box standing on the table
const Eigen::Vector3d kBoxHalf(0.03, 0.02, 0.05);

/// Table patch and the box's five visible faces, 4 mm apart, in base_footprint.
sensor_msgs::PointCloud2 sceneCloud() {
  std::vector<Eigen::Vector3f> pts;
  const double step = 0.004;
  for (double x = 0.45; x <= 0.8; x += step)
    for (double y = -0.15; y <= 0.15; y += step) {
      if (std::abs(x - kBoxCentre.x()) < kBoxHalf.x() && std::abs(y - kBoxCentre.y()) < kBoxHalf.y()) continue;
      pts.emplace_back(x, y, kTable);
    }
  const Eigen::Vector3d lo = kBoxCentre - kBoxHalf, hi = kBoxCentre + kBoxHalf;
  for (double a = lo.x(); a <= hi.x(); a += step)
    for (double b = lo.y(); b <= hi.y(); b += step) pts.emplace_back(a, b, hi.z());
  for (double z = lo.z(); z <= hi.z(); z += step) {
    for (double a = lo.x(); a <= hi.x(); a += step) pts.emplace_back(a, lo.y(), z), pts.emplace_back(a, hi.y(), z);
    for (double b = lo.y(); b <= hi.y(); b += step) pts.emplace_back(lo.x(), b, z), pts.emplace_back(hi.x(), b, z);
  }
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = "base_footprint";
  sensor_msgs::PointCloud2Modifier mod(msg);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(pts.size());
  sensor_msgs::PointCloud2Iterator<float> it(msg, "x");
  for (const auto& p : pts) {
    it[0] = p.x(), it[1] = p.y(), it[2] = p.z();
    ++it;
  }
  return msg;
}

class GraspTesterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("test_cloud", 1, true);
    feedback_pub_ = nh_.advertise<InteractiveMarkerFeedback>("grasp_tester/feedback", 10);
    init_sub_ = nh_.subscribe<visualization_msgs::InteractiveMarkerInit>(
        "grasp_tester/update_full", 1, [this](const visualization_msgs::InteractiveMarkerInitConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& im : m->markers)
            for (const auto& e : im.menu_entries) {
              // Check-box entries carry their state in the title: "[ ] ..." or "[x] ...".
              const bool box = e.title.rfind("[ ] ", 0) == 0 || e.title.rfind("[x] ", 0) == 0;
              menu_[box ? e.title.substr(4) : e.title] = e.id;
            }
        });
    results_sub_ = nh_.subscribe<MarkerArray>("grasp_tester/results", 5, [this](const MarkerArray::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      results_.push_back(m);
    });
    pose_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>("grasp_tester/pose", 5,
                                                          [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                            std::lock_guard<std::mutex> lock(mutex_);
                                                            pose_ = m;
                                                          });
    sensor_msgs::PointCloud2 cloud = sceneCloud();
    cloud.header.stamp = ros::Time::now();
    cloud_pub_.publish(cloud);
    ASSERT_TRUE(waitFor([this] { return menu_.count("Local adjust") && feedback_pub_.getNumSubscribers() > 0; }, 30))
        << "grasp_tester's marker and menu never arrived";
  }

  bool waitFor(const std::function<bool()>& done, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (done()) return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return done();
  }

  /// Marker pose whose target box centre sits at @p target, approaching straight down (Gx = -z).
  geometry_msgs::Pose topPose(const Eigen::Vector3d& target) const {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d offset = q * model_.box(grasp_adjust::BoxId::kTarget).centre().cast<double>();
    geometry_msgs::Pose p;
    p.position.x = target.x() - offset.x();
    p.position.y = target.y() - offset.y();
    p.position.z = target.z() - offset.z();
    p.orientation.x = q.x(), p.orientation.y = q.y(), p.orientation.z = q.z(), p.orientation.w = q.w();
    return p;
  }

  void send(uint8_t event, const geometry_msgs::Pose& pose, const std::string& entry = "") {
    InteractiveMarkerFeedback fb;
    fb.header.frame_id = "base_footprint";
    fb.header.stamp = ros::Time::now();
    fb.client_id = "/test_grasp_tester";
    fb.marker_name = "grasp";
    fb.control_name = entry.empty() ? "move_x" : "menu";
    fb.event_type = event;
    fb.pose = pose;
    if (!entry.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      fb.menu_entry_id = menu_.at(entry);
    }
    feedback_pub_.publish(fb);
  }

  /// Moves the marker and picks a menu entry; returns the next results array (null after @p seconds).
  MarkerArray::ConstPtr select(const geometry_msgs::Pose& pose, const std::string& entry, double seconds = 30) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      results_.clear();
    }
    send(InteractiveMarkerFeedback::POSE_UPDATE, pose);
    ros::WallDuration(0.3).sleep();  // the pose before the menu click, as rviz sends them
    send(InteractiveMarkerFeedback::MENU_SELECT, pose, entry);
    MarkerArray::ConstPtr out;
    waitFor(
        [&] {
          if (results_.empty()) return false;
          out = results_.back();
          return true;
        },
        seconds);
    return out;
  }

  static const visualization_msgs::Marker* find(const MarkerArray& a, const std::string& ns) {
    for (const auto& m : a.markers)
      if (m.ns == ns) return &m;
    return nullptr;
  }

  ros::NodeHandle nh_;
  ros::Publisher cloud_pub_, feedback_pub_;
  ros::Subscriber init_sub_, results_sub_, pose_sub_;
  std::mutex mutex_;
  std::map<std::string, uint32_t> menu_;
  std::vector<MarkerArray::ConstPtr> results_;
  geometry_msgs::PoseStamped::ConstPtr pose_;
  grasp_adjust::GripperModel model_;  // the defaults, as grasp_adjust's config file
};

TEST_F(GraspTesterTest, MenuHasEveryEntry) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const char* e : {"Score this pose", "Local adjust", "Global search", "Move marker to the chosen grasp",
                        "Snap to cloud", "Execute grasp", "Global search before executing", "Reset scene (simulator)"})
    EXPECT_TRUE(menu_.count(e)) << "menu entry missing: " << e;
}

TEST_F(GraspTesterTest, LocalAdjustPublishesCandidatesAndTheChosenGrasp) {
  // Slightly off the box's top centre: the local search must pull the hand onto the box.
  const geometry_msgs::Pose start = topPose(kBoxCentre + Eigen::Vector3d(0.015, -0.01, 0.02));
  const MarkerArray::ConstPtr r = select(start, "Local adjust");
  ASSERT_TRUE(r) << "no results within 30 s";
  const auto* chosen = find(*r, "chosen");
  const auto* text = find(*r, "breakdown");
  ASSERT_TRUE(chosen) << (find(*r, "status") ? find(*r, "status")->text : std::string("no chosen grasp"));
  ASSERT_TRUE(text);
  EXPECT_EQ(text->text.rfind("local adjust: cost ", 0), 0u) << text->text;
  EXPECT_NE(text->text.find("target "), std::string::npos) << "per-feature breakdown: " << text->text;
  EXPECT_EQ(r->markers.front().action, visualization_msgs::Marker::DELETEALL) << "old results are cleared first";
  // The chosen palm box is over the box: its xy within the box's footprint plus a few cm.
  EXPECT_NEAR(chosen->pose.position.x, kBoxCentre.x(), 0.06);
  EXPECT_NEAR(chosen->pose.position.y, kBoxCentre.y(), 0.06);
  EXPECT_GT(chosen->pose.position.z, kBoxCentre.z());
  EXPECT_GT(chosen->color.a, 0.9f) << "the chosen grasp is drawn opaque";

  // "Move marker to the chosen grasp": ~pose follows (and so would the marker in rviz).
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pose_.reset();
  }
  send(InteractiveMarkerFeedback::MENU_SELECT, start, "Move marker to the chosen grasp");
  ASSERT_TRUE(waitFor([this] { return pose_ != nullptr; }, 10));
  std::lock_guard<std::mutex> lock(mutex_);
  const double moved = std::hypot(pose_->pose.position.x - start.position.x, pose_->pose.position.y - start.position.y);
  EXPECT_GT(moved + std::abs(pose_->pose.position.z - start.position.z), 1e-4) << "marker did not move";
}

TEST_F(GraspTesterTest, ScoreInEmptySpaceReportsTheFailure) {
  // Far above and beside the box: nothing within reach of the hand.
  const MarkerArray::ConstPtr r = select(topPose(Eigen::Vector3d(0.3, 0.5, 1.4)), "Score this pose");
  ASSERT_TRUE(r) << "no results within 30 s";
  const auto* status = find(*r, "status");
  ASSERT_TRUE(status) << "a failure is shown as a status text";
  EXPECT_NE(status->text.find("score failed"), std::string::npos) << status->text;
  EXPECT_FALSE(find(*r, "chosen"));
}

TEST_F(GraspTesterTest, SnapMovesTheTargetOntoTheCloud) {
  // Target box centre 5 cm beside the box top: the snap centres it on the nearby points.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pose_.reset();
  }
  const Eigen::Vector3d start_target = kBoxCentre + Eigen::Vector3d(0.0, 0.0, 0.06);
  const MarkerArray::ConstPtr r = select(topPose(start_target), "Snap to cloud", 15);
  ASSERT_TRUE(r);
  const auto* status = find(*r, "status");
  ASSERT_TRUE(status);
  EXPECT_EQ(status->text.rfind("snapped onto ", 0), 0u) << status->text;
  ASSERT_TRUE(waitFor([this] { return pose_ != nullptr; }, 5));
  std::lock_guard<std::mutex> lock(mutex_);
  // Points within 8 cm of the target centre lie on the box top and sides: the centroid is below the start.
  EXPECT_LT(pose_->pose.position.z, topPose(start_target).position.z - 0.01);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_grasp_tester");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
