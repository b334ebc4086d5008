// End-to-end test of the adjust_grasp nodelet through a real SimpleActionClient.
#include "grasp_adjust/AdjustGraspAction.h"
#include "grasp_adjust/ScoreGrasp.h"
#include "synthetic_scene.h"

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/ros.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <limits>

using grasp_adjust::AdjustGraspAction;
using grasp_adjust::AdjustGraspGoal;
using grasp_adjust::AdjustGraspResult;
using grasp_adjust::AdjustGraspResultConstPtr;
using Client = actionlib::SimpleActionClient<AdjustGraspAction>;
namespace gt = grasp_adjust::testing;

namespace {

const Eigen::Vector3d kPivotG(0.16, 0, 0);

/// Camera 0.23 m above a box on the table, looking down; the camera frame "test_camera" is published on tf.
Eigen::Isometry3d cameraPose() { return gt::lookAt({0, 0, 0.23}, {0, 0, 0}); }

sensor_msgs::PointCloud2 sceneCloud(double box_width = 0.055, double box_length = 0.05) {
  gt::Scene scene;
  scene.shapes.push_back(gt::boxOnTable(0.0, 0.0, 0.0, Eigen::Vector3d(box_width, box_length, 0.08)));
  const auto cloud = gt::renderCloud(scene, cameraPose(), 160, 120, 80.0, 1.0, 0.0005, 3);
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(cloud, msg);
  msg.header.frame_id = "test_camera";
  msg.header.stamp = ros::Time::now();
  return msg;
}

geometry_msgs::PoseStamped topGrasp(double x, double y, double z) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "base_footprint";
  p.pose = tf2::toMsg(gt::topGrasp({x, y, z}, 0.0, kPivotG));
  return p;
}

AdjustGraspGoal goal(uint8_t mode, bool with_cloud = true) {
  AdjustGraspGoal g;
  g.mode = mode;
  g.intended_pose = topGrasp(0.01, 0.0, 0.07);
  if (with_cloud) g.cloud = sceneCloud();
  g.has_table = true;
  g.table_height = 0.0;
  return g;
}

class ActionServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    broadcaster_ = new tf2_ros::StaticTransformBroadcaster;
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(cameraPose());
    t.header.frame_id = "base_footprint";
    t.child_frame_id = "test_camera";
    t.header.stamp = ros::Time::now();
    broadcaster_->sendTransform(t);
  }
  static void TearDownTestSuite() { delete broadcaster_; }

  AdjustGraspResultConstPtr send(Client& client, const AdjustGraspGoal& g, actionlib::SimpleClientGoalState expected) {
    EXPECT_TRUE(client.waitForServer(ros::Duration(20.0)));
    client.sendGoal(g);
    EXPECT_TRUE(client.waitForResult(ros::Duration(20.0)));
    EXPECT_EQ(client.getState().toString(), expected.toString())
        << client.getState().getText() << " (error " << client.getResult()->error_code << ")";
    return client.getResult();
  }

  ros::NodeHandle nh_;
  static tf2_ros::StaticTransformBroadcaster* broadcaster_;
};
tf2_ros::StaticTransformBroadcaster* ActionServerTest::broadcaster_ = nullptr;

}  // namespace

TEST_F(ActionServerTest, LocalSearchSucceedsWithSortedResultsAndMarkers) {
  visualization_msgs::MarkerArrayConstPtr markers;
  ros::Subscriber sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "/adjust_grasp/markers", 1, [&](const visualization_msgs::MarkerArrayConstPtr& m) { markers = m; });
  Client client("adjust_grasp", true);
  size_t feedbacks = 0;
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  client.sendGoal(goal(AdjustGraspGoal::LOCAL_SEARCH), Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&](const grasp_adjust::AdjustGraspFeedbackConstPtr&) { ++feedbacks; });
  ASSERT_TRUE(client.waitForResult(ros::Duration(20.0)));
  ASSERT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  const auto result = client.getResult();
  EXPECT_EQ(result->error_code, AdjustGraspResult::SUCCESS);
  ASSERT_FALSE(result->grasps.empty());
  for (size_t i = 1; i < result->grasps.size(); ++i) EXPECT_LE(result->grasps[i - 1].cost, result->grasps[i].cost);
  const auto& best = result->grasps.front();
  EXPECT_EQ(best.pose.header.frame_id, "base_footprint");
  EXPECT_EQ(best.features.collision_points, 0u);
  EXPECT_GT(best.features.target_points, 5u);
  EXPECT_GT(best.gripper_opening, 0.05);
  EXPECT_LE(best.gripper_opening, 0.09);
  // The intended grasp was 1 cm off the box centre along x: the adjusted one is centred.
  Eigen::Isometry3d pose;
  tf2::fromMsg(best.pose.pose, pose);
  EXPECT_LT(std::abs((pose * kPivotG).x()), 0.004);
  EXPECT_GT(result->poses_evaluated, 10u);
  EXPECT_GE(feedbacks, 1u);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
  while (!markers && ros::WallTime::now() < until) ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(markers);
  EXPECT_GT(markers->markers.size(), 5u);
}

TEST_F(ActionServerTest, TopicCloudIsUsedAndStaleCloudRejected) {
  ros::Publisher pub = nh_.advertise<sensor_msgs::PointCloud2>("/test_cloud", 1, true);
  sensor_msgs::PointCloud2 old = sceneCloud();
  old.header.stamp = ros::Time::now() - ros::Duration(10.0);
  pub.publish(old);
  ros::WallDuration(0.5).sleep();
  Client client("adjust_grasp", true);
  auto stale = send(client, goal(AdjustGraspGoal::LOCAL_SEARCH, false), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(stale->error_code, AdjustGraspResult::STALE_CLOUD);
  EXPECT_NE(stale->error_message.find("old"), std::string::npos);
  pub.publish(sceneCloud());
  ros::WallDuration(0.5).sleep();
  auto fresh = send(client, goal(AdjustGraspGoal::GLOBAL_SEARCH, false), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_FALSE(fresh->grasps.empty());
}

TEST_F(ActionServerTest, GoalNamesAReceivedCloudByStamp) {
  ros::Publisher pub = nh_.advertise<sensor_msgs::PointCloud2>("/test_cloud", 2);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < until) ros::WallDuration(0.01).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);
  const sensor_msgs::PointCloud2 named = sceneCloud();
  pub.publish(named);
  ros::WallDuration(0.3).sleep();
  // A later cloud that sees nothing: the latest, which a goal without a stamp would use.
  sensor_msgs::PointCloud2 blank = sceneCloud();
  blank.header.stamp = named.header.stamp + ros::Duration(0.1);
  for (sensor_msgs::PointCloud2Iterator<float> x(blank, "x"); x != x.end(); ++x)
    x[0] = x[1] = x[2] = std::numeric_limits<float>::quiet_NaN();
  pub.publish(blank);
  ros::WallDuration(0.3).sleep();

  Client client("adjust_grasp", true);
  AdjustGraspGoal g = goal(AdjustGraspGoal::LOCAL_SEARCH, false);
  g.cloud_stamp = named.header.stamp;
  const auto found = send(client, g, actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_FALSE(found->grasps.empty());
  EXPECT_GT(found->prepare_time, 0.0);
  EXPECT_LE(found->prepare_time, found->search_time);
  const auto latest =
      send(client, goal(AdjustGraspGoal::LOCAL_SEARCH, false), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(latest->error_code, AdjustGraspResult::EMPTY_CLOUD);
  g.cloud_stamp = named.header.stamp - ros::Duration(5.0);
  const auto missing = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(missing->error_code, AdjustGraspResult::NO_CLOUD);
  EXPECT_NE(missing->error_message.find("no cloud stamped"), std::string::npos) << missing->error_message;
}

TEST_F(ActionServerTest, BadInputIsReportedWithACode) {
  Client client("adjust_grasp", true);
  Client slow("slow/adjust_grasp", true);
  // No cloud anywhere.
  auto r = send(slow, goal(AdjustGraspGoal::LOCAL_SEARCH, false), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::NO_CLOUD);
  // All-NaN cloud.
  AdjustGraspGoal g = goal(AdjustGraspGoal::LOCAL_SEARCH);
  pcl::PointCloud<pcl::PointXYZ> nan_cloud(4, 3, pcl::PointXYZ(NAN, NAN, NAN));
  pcl::toROSMsg(nan_cloud, g.cloud);
  g.cloud.header.frame_id = "test_camera";
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::EMPTY_CLOUD);
  // Unknown frame.
  g = goal(AdjustGraspGoal::LOCAL_SEARCH);
  g.cloud.header.frame_id = "nowhere";
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::TF_ERROR);
  EXPECT_NE(r->error_message.find("nowhere"), std::string::npos);
  // Unnormalised quaternion.
  g = goal(AdjustGraspGoal::LOCAL_SEARCH);
  g.intended_pose.pose.orientation.w *= 2.0;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_POSE);
  EXPECT_NE(r->error_message.find("normalise"), std::string::npos);
  // Unknown mode.
  g = goal(7);
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_GOAL);
  // An empty yaw window, and one reaching past a half turn.
  g = goal(AdjustGraspGoal::LOCAL_SEARCH);
  g.limit_yaw = true;
  g.min_yaw = 0.2;
  g.max_yaw = -0.2;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_GOAL);
  EXPECT_NE(r->error_message.find("yaw window"), std::string::npos);
  g.min_yaw = -4.0;
  g.max_yaw = 0.0;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_GOAL);
  // A box far wider than the hand, filling the view: no pose has it between the fingers without collision.
  g = goal(AdjustGraspGoal::LOCAL_SEARCH);
  g.cloud = sceneCloud(0.5, 0.5);
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::NO_VIABLE_GRASP);
  EXPECT_TRUE(r->grasps.empty());
  // The server still works afterwards.
  r = send(client, goal(AdjustGraspGoal::LOCAL_SEARCH), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_FALSE(r->grasps.empty());
}

TEST_F(ActionServerTest, YawWindowBoundsEveryResult) {
  Client client("adjust_grasp", true);
  AdjustGraspGoal g = goal(AdjustGraspGoal::GLOBAL_SEARCH);
  g.limit_yaw = true;
  g.min_yaw = 0.1;  // the intended yaw itself is outside: the search must turn at least this far
  g.max_yaw = 0.3;
  const auto r = send(client, g, actionlib::SimpleClientGoalState::SUCCEEDED);
  ASSERT_FALSE(r->grasps.empty());
  Eigen::Isometry3d intended;
  tf2::fromMsg(g.intended_pose.pose, intended);
  const Eigen::Vector3d gy0 = intended.linear().col(1);
  for (const auto& c : r->grasps) {
    Eigen::Isometry3d pose;
    tf2::fromMsg(c.pose.pose, pose);
    const Eigen::Vector3d gy = pose.linear().col(1);
    const double yaw = std::atan2(gy0.x() * gy.y() - gy0.y() * gy.x(), gy0.dot(gy));  // about world z from intended
    EXPECT_GE(yaw, 0.1 - 1e-6);
    EXPECT_LE(yaw, 0.3 + 1e-6);
  }
}

TEST_F(ActionServerTest, TargetRegionBoundsEveryResult) {
  Client client("adjust_grasp", true);
  AdjustGraspGoal g = goal(AdjustGraspGoal::GLOBAL_SEARCH);
  // The region is the aimed object's bounds (the 5.5 x 5 x 8 cm box, grown by 1.5 cm): the grasp point and most of
  // the points between the fingers (max_outside_region) must lie in it. The intended pivot (x 0.06) is outside:
  // every result must have moved into it.
  g.intended_pose = topGrasp(0.06, 0.0, 0.07);
  g.has_target_region = true;
  g.target_min.x = -0.0425;
  g.target_min.y = -0.04;
  g.target_min.z = 0.0;
  g.target_max.x = 0.0425;
  g.target_max.y = 0.04;
  g.target_max.z = 0.095;
  auto r = send(client, g, actionlib::SimpleClientGoalState::SUCCEEDED);
  ASSERT_FALSE(r->grasps.empty());
  for (const auto& c : r->grasps) {
    Eigen::Isometry3d pose;
    tf2::fromMsg(c.pose.pose, pose);
    const Eigen::Vector3d pivot = pose * kPivotG;
    EXPECT_LE(std::abs(pivot.x()), 0.0425 + 1e-6) << pivot.transpose();
    EXPECT_LE(std::abs(pivot.y()), 0.04 + 1e-6) << pivot.transpose();
    EXPECT_LE(pivot.z(), 0.095 + 1e-6) << pivot.transpose();
  }
  // A sliver of the box as the region holds the grasp point but not the points between the fingers: nothing viable,
  // and the message names the region's rejections.
  g.target_min.x = 0.015;
  g.target_max.x = 0.03;
  g.target_min.y = -0.01;
  g.target_max.y = 0.01;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::NO_VIABLE_GRASP);
  EXPECT_NE(r->error_message.find("max_outside_region"), std::string::npos) << r->error_message;
  // A region with no object: nothing viable, and the message says why.
  g.target_min.x = 0.3;
  g.target_max.x = 0.4;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::NO_VIABLE_GRASP);
  EXPECT_NE(r->error_message.find("target region"), std::string::npos) << r->error_message;
  // Corners the wrong way round, or not finite.
  g.target_min.x = 0.05;
  g.target_max.x = 0.0;
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_GOAL);
  EXPECT_NE(r->error_message.find("target region"), std::string::npos) << r->error_message;
  g.target_max.x = std::numeric_limits<double>::quiet_NaN();
  r = send(client, g, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(r->error_code, AdjustGraspResult::INVALID_GOAL);
}

TEST_F(ActionServerTest, PreemptionIsHonouredQuickly) {
  Client slow("slow/adjust_grasp", true);
  ASSERT_TRUE(slow.waitForServer(ros::Duration(20.0)));
  AdjustGraspGoal g = goal(AdjustGraspGoal::GLOBAL_SEARCH);
  g.cloud = sceneCloud();
  // Time an uninterrupted run first, so the test knows the search is long enough to be preempted.
  const ros::WallTime t0 = ros::WallTime::now();
  slow.sendGoal(g);
  ASSERT_TRUE(slow.waitForResult(ros::Duration(60.0)));
  const double full = (ros::WallTime::now() - t0).toSec();
  slow.sendGoal(g);
  ros::WallDuration(std::min(0.3 * full, 0.05)).sleep();
  const ros::WallTime cancel_time = ros::WallTime::now();
  slow.cancelGoal();
  ASSERT_TRUE(slow.waitForResult(ros::Duration(10.0)));
  const double latency = (ros::WallTime::now() - cancel_time).toSec();
  EXPECT_EQ(slow.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << "full run " << full << " s";
  EXPECT_LT(latency, 0.5 * full + 0.05) << "full run " << full << " s";
}

TEST_F(ActionServerTest, ScoreServiceScoresOnePose) {
  ros::ServiceClient client = nh_.serviceClient<grasp_adjust::ScoreGrasp>("score_grasp");
  ASSERT_TRUE(client.waitForExistence(ros::Duration(20.0)));
  grasp_adjust::ScoreGrasp srv;
  srv.request.pose = topGrasp(0.0, 0.0, 0.07);
  srv.request.cloud = sceneCloud();
  srv.request.has_table = true;
  ASSERT_TRUE(client.call(srv));
  EXPECT_EQ(srv.response.error_code, AdjustGraspResult::SUCCESS) << srv.response.error_message;
  EXPECT_GT(srv.response.grasp.features.target_points, 5u);
  EXPECT_LT(srv.response.grasp.cost, 0.0);
  srv.request.pose.pose.orientation.x += 0.3;  // no longer unit length
  ASSERT_TRUE(client.call(srv));
  EXPECT_EQ(srv.response.error_code, AdjustGraspResult::INVALID_POSE);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_action_server");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
