// stereo_image_proc's cloud from simulated frames against the simulator's ground-truth depth
// (rostest: test/stereo_image_proc.test).
#include "pr2_sim_bullet/camera_model.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

namespace {

std::mutex mutex;
std::map<ros::Time, sensor_msgs::ImageConstPtr> depths;
std::vector<sensor_msgs::PointCloud2ConstPtr> clouds;

void onDepth(const sensor_msgs::ImageConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  depths[m->header.stamp] = m;
}
void onCloud(const sensor_msgs::PointCloud2ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  clouds.push_back(m);
}

}  // namespace

TEST(StereoImageProc, CloudDepthsMatchTheGroundTruth) {
  ros::NodeHandle nh;
  ros::Subscriber d = nh.subscribe("gripper_stereo/left/depth_ground_truth", 10, onDepth);
  ros::Subscriber c = nh.subscribe("gripper_stereo/points2", 10, onCloud);
  // A cloud and the ground truth of the same exposure (identical stamps), within 120 s of wall time.
  sensor_msgs::PointCloud2ConstPtr cloud;
  sensor_msgs::ImageConstPtr truth;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(120);
  while (!truth && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.1).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& cl : clouds) {
      auto it = depths.find(cl->header.stamp);
      if (it != depths.end()) {
        cloud = cl;
        truth = it->second;
      }
    }
  }
  ASSERT_TRUE(truth) << "no cloud with a matching ground-truth depth image";
  ASSERT_EQ(truth->encoding, "32FC1");
  const pr2_sim_bullet::CameraModel camera = pr2_sim_bullet::CameraModel::wge100Gripper();
  std::vector<double> errors;
  for (sensor_msgs::PointCloud2ConstIterator<float> it(*cloud, "x"); it != it.end(); ++it) {
    const double x = it[0], y = it[1], z = it[2];
    if (!std::isfinite(z) || z <= 0) continue;
    // The cloud lives in the rectified (undistorted) left camera; the ground truth in its distorted image.
    const Eigen::Vector2d px = camera.distort(Eigen::Vector2d(x / z, y / z));
    const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= static_cast<int>(truth->width) || v >= static_cast<int>(truth->height)) continue;
    float gt;
    std::memcpy(&gt, &truth->data[v * truth->step + u * sizeof(float)], sizeof(float));
    if (!(gt > 0)) continue;
    errors.push_back(std::abs(z - gt) / gt);
  }
  ASSERT_GT(errors.size(), 5000u) << "stereo_image_proc should find a dense cloud on the textured scene";
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p90 = errors[errors.size() * 9 / 10];
  RecordProperty("points", static_cast<int>(errors.size()));
  RecordProperty("median_relative_error_permille", static_cast<int>(median * 1000));
  RecordProperty("median_relative_error_ppm", static_cast<int>(median * 1e6));
  RecordProperty("p90_relative_error_ppm", static_cast<int>(p90 * 1e6));
  EXPECT_LT(median, 0.01) << "median relative depth error";
  EXPECT_LT(p90, 0.04) << "90th percentile (block matching errs at depth edges)";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stereo_cloud_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
