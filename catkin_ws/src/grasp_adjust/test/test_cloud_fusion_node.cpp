// The cloud_fusion nodelet (rostest: test/cloud_fusion.test): two cameras see a box; it moves; the map follows.
#include "grasp_adjust/ClearBox.h"
#include "grasp_adjust/SaveMap.h"

#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <Eigen/Geometry>

#include <cstdio>
#include <fstream>

namespace {

/// Camera @p name at @p origin (map frame) looking at the table centre; its cloud of the table and a box.
struct Camera {
  std::string frame;
  Eigen::Isometry3f pose;  // map <- camera (z forward)
};

Camera makeCamera(const std::string& frame, const Eigen::Vector3f& origin) {
  const Eigen::Vector3f target(0.2f, 0.2f, 0.0f);
  const Eigen::Vector3f z = (target - origin).normalized();
  const Eigen::Vector3f x = z.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f y = z.cross(x);
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() << x, y, z;
  pose.translation() = origin;
  return {frame, pose};
}

sensor_msgs::PointCloud2Ptr view(const Camera& cam, const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max) {
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Vector3f o = cam.pose.translation();
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const Eigen::Vector3f dir =
          (cam.pose.linear() * Eigen::Vector3f((u - 80) / 100.0f, (v - 60) / 100.0f, 1)).normalized();
      float t = dir.z() < 0 ? -o.z() / dir.z() : 1e9f;
      float t0 = 0, t1 = 1e9f;
      for (int k = 0; k < 3; ++k) {
        const float a = (box_min[k] - o[k]) / dir[k], b = (box_max[k] - o[k]) / dir[k];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
      }
      if (t0 <= t1 && t0 < t) t = t0;
      const Eigen::Vector3f p = o + t * dir;
      if (t < 1e8f && p.x() >= 0 && p.x() <= 0.4f && p.y() >= 0 && p.y() <= 0.4f)
        pts.push_back(cam.pose.inverse() * p);  // in the camera frame
    }
  sensor_msgs::PointCloud2Ptr msg(new sensor_msgs::PointCloud2);
  msg->header.frame_id = cam.frame;
  msg->header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier mod(*msg);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(pts.size());
  sensor_msgs::PointCloud2Iterator<float> it(*msg, "x");
  for (const auto& p : pts) {
    it[0] = p.x();
    it[1] = p.y();
    it[2] = p.z();
    ++it;
  }
  return msg;
}

/// Occupied points of the latest map inside a box, and whether normals are present.
int countIn(const sensor_msgs::PointCloud2& c, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  int n = 0;
  for (sensor_msgs::PointCloud2ConstIterator<float> it(c, "x"); it != it.end(); ++it)
    n += it[0] >= lo.x() && it[1] >= lo.y() && it[2] >= lo.z() && it[0] <= hi.x() && it[1] <= hi.y() && it[2] <= hi.z();
  return n;
}

sensor_msgs::PointCloud2ConstPtr nextMap(ros::NodeHandle& nh) {
  return ros::topic::waitForMessage<sensor_msgs::PointCloud2>("cloud_fusion/occupied_cloud", nh, ros::Duration(10));
}

}  // namespace

TEST(CloudFusionNode, FusesViewsFollowsAMovedBoxAndServesItsServices) {
  ros::NodeHandle nh;
  tf2_ros::StaticTransformBroadcaster tf;
  const Camera cams[2] = {makeCamera("camera_a", {0.2f, -0.25f, 0.45f}), makeCamera("camera_b", {-0.25f, 0.2f, 0.45f})};
  std::vector<geometry_msgs::TransformStamped> tfs;
  for (const auto& c : cams) {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = "map";
    t.child_frame_id = c.frame;
    t.transform.translation.x = c.pose.translation().x();
    t.transform.translation.y = c.pose.translation().y();
    t.transform.translation.z = c.pose.translation().z();
    const Eigen::Quaternionf q(c.pose.linear());
    t.transform.rotation.w = q.w();
    t.transform.rotation.x = q.x();
    t.transform.rotation.y = q.y();
    t.transform.rotation.z = q.z();
    tfs.push_back(t);
  }
  tf.sendTransform(tfs);
  ros::Publisher pubs[2] = {nh.advertise<sensor_msgs::PointCloud2>("camera_a/points", 2),
                            nh.advertise<sensor_msgs::PointCloud2>("camera_b/points", 2)};
  ros::WallDuration(1.0).sleep();  // connections and tf
  const Eigen::Vector3f a_lo(0.10f, 0.10f, 0.0f), a_hi(0.16f, 0.16f, 0.08f);
  const Eigen::Vector3f b_lo(0.24f, 0.24f, 0.0f), b_hi(0.30f, 0.30f, 0.08f);
  const Eigen::Vector3f up(0, 0, 0.012f), m(0.004f, 0.004f, 0.004f);
  auto feed = [&](const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, int rounds) {
    for (int r = 0; r < rounds; ++r)
      for (int k = 0; k < 2; ++k) {
        pubs[k].publish(view(cams[k], lo, hi));
        ros::WallDuration(0.15).sleep();
      }
  };
  feed(a_lo, a_hi, 2);
  auto map = nextMap(nh);
  ASSERT_TRUE(map) << "no fused cloud";
  EXPECT_EQ(map->header.frame_id, "map");
  bool has_normals = false;
  for (const auto& f : map->fields) has_normals |= f.name == "normal_z";
  EXPECT_TRUE(has_normals);
  const int before = countIn(*map, a_lo + up, a_hi + m);
  EXPECT_GT(before, 80);
  feed(b_lo, b_hi, 6);
  ros::WallDuration(0.8).sleep();
  map = nextMap(nh);
  ASSERT_TRUE(map);
  EXPECT_LT(countIn(*map, a_lo + up, a_hi + m), before / 10) << "the moved box stays in the map";
  EXPECT_GT(countIn(*map, b_lo + up, b_hi + m), 80);

  grasp_adjust::SaveMap save;
  save.request.path = "/tmp/cloud_fusion_test.bt";
  ASSERT_TRUE(ros::service::call("cloud_fusion/save", save));
  EXPECT_TRUE(save.response.success) << save.response.message;
  EXPECT_TRUE(std::ifstream(save.request.path).good());
  std::remove(save.request.path.c_str());
  save.request.path = "/nonexistent_dir/x.bt";
  ASSERT_TRUE(ros::service::call("cloud_fusion/save", save));
  EXPECT_FALSE(save.response.success);

  grasp_adjust::ClearBox clear;
  clear.request.min.x = b_lo.x() - 0.01;
  clear.request.min.y = b_lo.y() - 0.01;
  clear.request.min.z = 0.005;
  clear.request.max.x = b_hi.x() + 0.01;
  clear.request.max.y = b_hi.y() + 0.01;
  clear.request.max.z = 0.1;
  ASSERT_TRUE(ros::service::call("cloud_fusion/clear_box", clear));
  EXPECT_TRUE(clear.response.success);
  ros::WallDuration(0.8).sleep();
  map = nextMap(nh);
  ASSERT_TRUE(map);
  EXPECT_EQ(countIn(*map, b_lo + up, b_hi + m), 0);
  clear.request.max.x = -1;  // min above max
  ASSERT_TRUE(ros::service::call("cloud_fusion/clear_box", clear));
  EXPECT_FALSE(clear.response.success);

  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::call("cloud_fusion/reset", reset));
  ros::WallDuration(0.8).sleep();
  map = nextMap(nh);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->width * map->height, 0u) << "reset empties the map";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "cloud_fusion_node_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
