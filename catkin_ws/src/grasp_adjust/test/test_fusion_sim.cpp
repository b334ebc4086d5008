// Cloud fusion on simulated gripper clouds (rostest: test/fusion_sim.test): a removed box vanishes from the map.
#include "pr2_sim_bullet/LoadScene.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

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

}  // namespace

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
