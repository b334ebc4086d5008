/**
 * @file test_ros_conversions.cpp
 * @brief The ROS layer's message conversions, without a roscore.
 */
#include "../src/nodelets/ros_conversions.h"

#include <gtest/gtest.h>
#include <pcl_conversions/pcl_conversions.h>

#include <cmath>
#include <limits>

namespace {

/// An organised xyz + rgb cloud like the stereo chain's, with invalid (NaN) pixels.
sensor_msgs::PointCloud2 organisedCloud(int width, int height) {
  pcl::PointCloud<pcl::PointXYZRGB> c(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      pcl::PointXYZRGB& p = c.at(u, v);
      const bool valid = (u + 3 * v) % 7 != 0;
      const float nan = std::numeric_limits<float>::quiet_NaN();
      p.x = valid ? 0.001f * u : nan;
      p.y = valid ? -0.002f * v : nan;
      p.z = valid ? 0.3f + 0.0005f * (u + v) : nan;
      p.r = static_cast<uint8_t>(u);
      p.g = static_cast<uint8_t>(v);
      p.b = 7;
    }
  }
  c.is_dense = false;
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(c, msg);
  msg.header.frame_id = "left_optical";
  msg.header.stamp = ros::Time(12, 345000);
  return msg;
}

TEST(XyzFromMsg, EqualsPclConversionAndReusesItsBuffer) {
  const sensor_msgs::PointCloud2 msg = organisedCloud(64, 48);
  pcl::PointCloud<pcl::PointXYZ> reference;
  pcl::fromROSMsg(msg, reference);

  pcl::PointCloud<pcl::PointXYZ> ours;
  grasp_adjust::xyzFromMsg(msg, &ours);
  ASSERT_EQ(ours.width, reference.width);
  ASSERT_EQ(ours.height, reference.height);
  ASSERT_EQ(ours.size(), reference.size());
  EXPECT_EQ(ours.header.frame_id, "left_optical");
  EXPECT_EQ(ours.header.stamp, reference.header.stamp);
  EXPECT_FALSE(ours.is_dense);
  size_t nan = 0;
  for (size_t i = 0; i < ours.size(); ++i) {
    if (std::isnan(reference[i].x)) {
      ++nan;
      EXPECT_TRUE(std::isnan(ours[i].x) && std::isnan(ours[i].y) && std::isnan(ours[i].z)) << i;
      continue;
    }
    EXPECT_EQ(ours[i].x, reference[i].x) << i;
    EXPECT_EQ(ours[i].y, reference[i].y) << i;
    EXPECT_EQ(ours[i].z, reference[i].z) << i;
  }
  EXPECT_GT(nan, 0u);

  // A second cloud of the same size lands in the same memory; a dense one is flagged dense.
  const pcl::PointXYZ* before = ours.points.data();
  sensor_msgs::PointCloud2 dense = organisedCloud(64, 48);
  pcl::PointCloud<pcl::PointXYZ> all(64, 48, pcl::PointXYZ(0.1f, 0.2f, 0.3f));
  pcl::toROSMsg(all, dense);
  grasp_adjust::xyzFromMsg(dense, &ours);
  EXPECT_EQ(ours.points.data(), before);
  EXPECT_TRUE(ours.is_dense);
  EXPECT_EQ(ours.at(5, 7).z, 0.3f);
}

}  // namespace
