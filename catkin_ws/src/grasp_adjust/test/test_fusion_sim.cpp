// Cloud fusion on simulated gripper clouds (rostest: test/fusion_sim.test): a removed box vanishes from the map;
// the hand filter keeps the camera's own fingers out of it.
#include "grasp_adjust/gripper_model.h"
#include "pr2_sim_bullet/LoadScene.h"

#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace {

/// Occupied voxels of the fused map above the table inside the box of stereo_box_15cm.yaml (world frame).
int boxVoxels(const sensor_msgs::PointCloud2& map) {
  int n = 0;
  for (sensor_msgs::PointCloud2ConstIterator<float> it(map, "x"); it != it.end(); ++it)
    n += it[0] > 0.62 && it[0] < 0.69 && it[1] > -0.02 && it[1] < 0.05 && it[2] > 0.80 && it[2] < 0.92;
  return n;
}

/// The latest map after @p seconds of wall time.
int boxVoxelsAfter(ros::NodeHandle& nh, double seconds) {
  ros::WallDuration(seconds).sleep();
  const auto map =
      ros::topic::waitForMessage<sensor_msgs::PointCloud2>("cloud_fusion/occupied_cloud", nh, ros::Duration(20));
  return map ? boxVoxels(*map) : -1;
}

/// Occupied voxels of the map on @p topic inside the palm or finger boxes of the hand at its current pose.
int handVoxels(ros::NodeHandle& nh, const std::string& topic, const tf2_ros::Buffer& tf) {
  const auto map = ros::topic::waitForMessage<sensor_msgs::PointCloud2>(topic, nh, ros::Duration(20));
  if (!map) return -1;
  const auto palm = tf2::transformToEigen(
      tf.lookupTransform(map->header.frame_id, "r_gripper_palm_link", ros::Time(0), ros::Duration(5)));
  const grasp_adjust::GripperModel model =
      grasp_adjust::GripperModel::fromYamlFile(ros::package::getPath("grasp_adjust") + "/config/gripper_model.yaml");
  std::vector<Eigen::Vector3f> points;
  for (sensor_msgs::PointCloud2ConstIterator<float> it(*map, "x"); it != it.end(); ++it)
    points.emplace_back(it[0], it[1], it[2]);
  int n = 0;
  for (const auto id :
       {grasp_adjust::BoxId::kPalm, grasp_adjust::BoxId::kLeftFinger, grasp_adjust::BoxId::kRightFinger})
    n += static_cast<int>(model.pointsInBox(points, palm.cast<float>(), id).size());
  return n;
}

}  // namespace

TEST(FusionOnTheSimulator, TheHandFilterKeepsTheFingersOutOfTheMap) {
  ros::NodeHandle nh;
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  // Both maps fill while the hand looks at the box; the unfiltered one gets the fingers the camera sees.
  int unfiltered = 0;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90);
  while (unfiltered < 5 && ros::WallTime::now() < deadline) {
    ros::WallDuration(2.0).sleep();
    unfiltered = handVoxels(nh, "cloud_fusion_unfiltered/occupied_cloud", tf);
  }
  RecordProperty("hand_voxels_unfiltered", unfiltered);
  ASSERT_GE(unfiltered, 5) << "the camera does not see the fingers: nothing for the filter to do";
  const int filtered = handVoxels(nh, "cloud_fusion/occupied_cloud", tf);
  RecordProperty("hand_voxels_filtered", filtered);
  EXPECT_EQ(filtered, 0) << "the hand's own points are in the filtered map";
}

TEST(FusionOnTheSimulator, ARemovedBoxVanishesAfterTheNextViews) {
  ros::NodeHandle nh;
  // Someone must want the cloud for the chain to run (lazy): the fusion nodelet subscribes to it.
  int before = 0;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90);
  while (before < 50 && ros::WallTime::now() < deadline) before = boxVoxelsAfter(nh, 2.0);
  ASSERT_GE(before, 50) << "the box top is not in the fused map";
  RecordProperty("box_voxels_before", before);

  ros::ServiceClient load = nh.serviceClient<pr2_sim_bullet::LoadScene>("load_scene");
  ASSERT_TRUE(load.waitForExistence(ros::Duration(10)));
  pr2_sim_bullet::LoadScene srv;
  srv.request.path = "empty_table.yaml";
  ASSERT_TRUE(load.call(srv) && srv.response.success) << srv.response.message;
  int after = before;
  const ros::WallTime deadline2 = ros::WallTime::now() + ros::WallDuration(60);
  while (after > before / 10 && ros::WallTime::now() < deadline2) after = boxVoxelsAfter(nh, 2.0);
  RecordProperty("box_voxels_after", after);
  EXPECT_LE(after, before / 10) << "the removed box stays in the map";
  EXPECT_GE(after, 0) << "no map";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fusion_sim_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
