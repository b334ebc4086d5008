// The replay input through the whole chain to a cloud (rostest: test/replay_chain.test).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace {
/// Median depth of the valid points in the rectangle [u0, u1) x [v0, v1) of an organised cloud, and their share.
std::pair<double, double> medianDepth(const sensor_msgs::PointCloud2& c, int u0, int u1, int v0, int v1) {
  std::vector<float> z;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      float p[3];
      std::memcpy(p, &c.data[v * c.row_step + u * c.point_step], sizeof(p));
      if (std::isfinite(p[2])) z.push_back(p[2]);
    }
  if (z.empty()) return {0, 0};
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  return {z[z.size() / 2], static_cast<double>(z.size()) / ((u1 - u0) * (v1 - v0))};
}
}  // namespace

TEST(ReplayChain, RecordedPairsBecomeACloudOfTheRecordedScene) {
  ros::NodeHandle nh;
  const auto cloud =
      ros::topic::waitForMessage<sensor_msgs::PointCloud2>("gripper_stereo/points2", nh, ros::Duration(60));
  ASSERT_TRUE(cloud) << "no cloud from the replayed frames within 60 s";
  ASSERT_EQ(cloud->width, 640u);
  ASSERT_EQ(cloud->height, 480u);
  EXPECT_EQ(cloud->header.frame_id, "r_gripper_stereo_left_optical_frame");
  // The box face (left image columns 260-379, rows 180-299) at 0.12 m and the plane around it at 0.20 m.
  const auto box = medianDepth(*cloud, 280, 360, 200, 280);
  const auto plane = medianDepth(*cloud, 430, 600, 60, 420);
  EXPECT_NEAR(box.first, 0.12, 0.002);
  EXPECT_GT(box.second, 0.9);
  EXPECT_NEAR(plane.first, 0.20, 0.003);
  EXPECT_GT(plane.second, 0.9);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "replay_chain_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
