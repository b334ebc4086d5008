// gripper_stereo_driver's nodelet chain on simulated frames (rostest: test/gripper_stereo_chain.test).
#include "gripper_stereo_driver/ProjectorState.h"
#include "pr2_sim_bullet/LoadScene.h"
#include "pr2_sim_bullet/camera_model.h"

#include <XmlRpcValue.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <vector>

namespace {

std::mutex mutex;
std::map<ros::Time, bool> lit_at;                      // the simulator's own projector state per exposure
std::vector<ros::Time> textured_stamps, plain_stamps;  // what the projector sync routed where
std::map<ros::Time, sensor_msgs::ImageConstPtr> depths;
std::vector<sensor_msgs::PointCloud2ConstPtr> clouds;

/// Subscribers of @p topic according to the master.
std::set<std::string> subscribersOf(const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::set<std::string> out;
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return out;
  XmlRpc::XmlRpcValue& subs = payload[1];
  for (int i = 0; i < subs.size(); ++i) {
    if (static_cast<std::string>(subs[i][0]) != topic) continue;
    for (int j = 0; j < subs[i][1].size(); ++j) out.insert(static_cast<std::string>(subs[i][1][j]));
  }
  return out;
}

/// Subscribes a lambda (roscpp's overloads cannot deduce one).
template <class M, class F>
ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic, int queue, F f) {
  return nh.subscribe<M>(topic, queue, boost::function<void(const boost::shared_ptr<const M>&)>(f));
}

bool waitFor(const std::function<bool()>& done, double seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < deadline) {
    if (done()) return true;
    ros::WallDuration(0.05).sleep();
  }
  return done();
}

struct BoxCheck {
  int box_pixels = 0, valid = 0;
  double median_error = 1e9;
};

/// Compares the newest cloud that has a ground-truth depth image with it, on the pixels of the box (their ground
/// truth point in the world lies inside @p box_min .. @p box_max), eroded by 3 px against depth edges.
BoxCheck checkBox(const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max, const ros::Time& after) {
  sensor_msgs::PointCloud2ConstPtr cloud;
  sensor_msgs::ImageConstPtr truth;
  waitFor(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        for (auto it = clouds.rbegin(); it != clouds.rend(); ++it) {
          if ((*it)->header.stamp <= after) continue;
          auto d = depths.find((*it)->header.stamp);
          if (d != depths.end()) {
            cloud = *it;
            truth = d->second;
            return true;
          }
        }
        return false;
      },
      90);
  BoxCheck result;
  if (!cloud) return result;
  // The hand stays at home during the test: the latest transform is the one of the exposure.
  static tf2_ros::Buffer buffer;
  static tf2_ros::TransformListener listener(buffer);
  const Eigen::Isometry3d world_camera =
      tf2::transformToEigen(buffer.lookupTransform("world", cloud->header.frame_id, ros::Time(0), ros::Duration(5.0)));
  const pr2_sim_bullet::CameraModel camera = pr2_sim_bullet::CameraModel::wge100Gripper();
  const int w = truth->width, h = truth->height;
  cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
  auto gt = [&](int u, int v) {
    float z;
    std::memcpy(&z, &truth->data[v * truth->step + u * sizeof(float)], sizeof(float));
    return z;
  };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float z = gt(u, v);
      if (!(z > 0)) continue;
      const Eigen::Vector2d n = camera.undistort(Eigen::Vector2d(u, v));
      const Eigen::Vector3d p = world_camera * Eigen::Vector3d(n.x() * z, n.y() * z, z);
      if ((p.array() >= box_min.array() - 0.002).all() && (p.array() <= box_max.array() + 0.002).all())
        mask.at<uint8_t>(v, u) = 255;
    }
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  // The organised cloud is in the rectified (undistorted, same rotation) left camera: pixel = P * point.
  const double f = camera.fx(), cx = camera.cx(), cy = camera.cy();
  std::vector<double> errors;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!mask.at<uint8_t>(v, u)) continue;
      ++result.box_pixels;
      const Eigen::Vector2d n = camera.undistort(Eigen::Vector2d(u, v));
      const int ru = static_cast<int>(std::lround(f * n.x() + cx)), rv = static_cast<int>(std::lround(f * n.y() + cy));
      if (ru < 0 || rv < 0 || ru >= static_cast<int>(cloud->width) || rv >= static_cast<int>(cloud->height)) continue;
      float xyz[3];
      std::memcpy(xyz, &cloud->data[rv * cloud->row_step + ru * cloud->point_step], sizeof(xyz));
      if (!std::isfinite(xyz[2])) continue;
      ++result.valid;
      errors.push_back(std::abs(xyz[2] - gt(u, v)));
    }
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    result.median_error = errors[errors.size() / 2];
  }
  return result;
}

}  // namespace

// First, before anything else subscribes to the chain: it does no work while nothing subscribes.
TEST(GripperStereoChain, SubscribesToItsInputOnlyWhileItsOutputIsWanted) {
  ros::NodeHandle nh;
  const std::string input = nh.resolveName("gripper_stereo/textured/left/image_raw");
  ASSERT_TRUE(waitFor(
      [&] {
        return ros::topic::waitForMessage<sensor_msgs::Image>("gripper_stereo/left/image_raw", ros::Duration(1.0)) !=
               nullptr;
      },
      60))
      << "no simulated frames";
  EXPECT_TRUE(subscribersOf(input).empty()) << "the chain reads frames with no one listening";
  {
    ros::Subscriber s = subscribe<sensor_msgs::PointCloud2>(nh, "gripper_stereo/points2", 1,
                                                            [](const sensor_msgs::PointCloud2ConstPtr&) {});
    EXPECT_TRUE(waitFor([&] { return subscribersOf(input).size() == 1; }, 10)) << "the cloud's subscriber does not "
                                                                                  "reach the rectifier's input";
  }
  EXPECT_TRUE(waitFor([&] { return subscribersOf(input).empty(); }, 10)) << "input kept after the output's release";
}

TEST(GripperStereoChain, AlternateModeSeparatesTexturedAndPlainFrames) {
  ros::NodeHandle nh;
  ros::Subscriber s0 = subscribe<gripper_stereo_driver::ProjectorState>(
      nh, "gripper_stereo/projector_state", 50, [](const gripper_stereo_driver::ProjectorStateConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        lit_at[m->header.stamp] = m->lit;
      });
  ros::Subscriber s1 = subscribe<sensor_msgs::Image>(nh, "gripper_stereo/textured/left/image_raw", 10,
                                                     [](const sensor_msgs::ImageConstPtr& m) {
                                                       std::lock_guard<std::mutex> lock(mutex);
                                                       textured_stamps.push_back(m->header.stamp);
                                                     });
  ros::Subscriber s2 = subscribe<sensor_msgs::Image>(nh, "gripper_stereo/plain/left/image_raw", 10,
                                                     [](const sensor_msgs::ImageConstPtr& m) {
                                                       std::lock_guard<std::mutex> lock(mutex);
                                                       plain_stamps.push_back(m->header.stamp);
                                                     });
  ASSERT_TRUE(waitFor(
      [] {
        std::lock_guard<std::mutex> lock(mutex);
        return textured_stamps.size() >= 5 && plain_stamps.size() >= 5;
      },
      90));
  ros::WallDuration(0.5).sleep();  // the last states
  std::lock_guard<std::mutex> lock(mutex);
  int misrouted = 0, checked = 0;
  for (const auto& t : textured_stamps)
    if (lit_at.count(t)) ++checked, misrouted += !lit_at[t];
  for (const auto& t : plain_stamps)
    if (lit_at.count(t)) ++checked, misrouted += lit_at[t];
  EXPECT_GE(checked, 8);
  EXPECT_EQ(misrouted, 0);
  RecordProperty("textured", static_cast<int>(textured_stamps.size()));
  RecordProperty("plain", static_cast<int>(plain_stamps.size()));
}

TEST(GripperStereoChain, CloudMatchesTheGroundTruthAt15And10cm) {
  ros::NodeHandle nh;
  ros::Subscriber d = subscribe<sensor_msgs::Image>(nh, "gripper_stereo/left/depth_ground_truth", 10,
                                                    [](const sensor_msgs::ImageConstPtr& m) {
                                                      std::lock_guard<std::mutex> lock(mutex);
                                                      depths[m->header.stamp] = m;
                                                    });
  ros::Subscriber c = subscribe<sensor_msgs::PointCloud2>(nh, "gripper_stereo/points2", 5,
                                                          [](const sensor_msgs::PointCloud2ConstPtr& m) {
                                                            std::lock_guard<std::mutex> lock(mutex);
                                                            clouds.push_back(m);
                                                            if (clouds.size() > 6) clouds.erase(clouds.begin());
                                                          });
  // Box of stereo_box_15cm.yaml: 6 x 6 x 16.5 cm on the table (0.75 m) at (0.655, 0.015).
  BoxCheck at15 = checkBox({0.625, -0.015, 0.75}, {0.685, 0.045, 0.915}, ros::Time(0));
  ASSERT_GT(at15.box_pixels, 2000) << "the box is not in view";
  const double valid15 = static_cast<double>(at15.valid) / at15.box_pixels;
  // Measured 0.898-0.912 across runs (the frame the check lands on varies), so 0.88 leaves room for that spread.
  EXPECT_GE(valid15, 0.88) << "valid fraction of the box's pixels at 15 cm";
  EXPECT_LE(at15.median_error, 0.001) << "median absolute depth error (m) at 15 cm";
  RecordProperty("valid_permille_15cm", static_cast<int>(valid15 * 1000));
  RecordProperty("median_error_um_15cm", static_cast<int>(at15.median_error * 1e6));

  ros::ServiceClient load = nh.serviceClient<pr2_sim_bullet::LoadScene>("load_scene");
  ASSERT_TRUE(load.waitForExistence(ros::Duration(10)));
  pr2_sim_bullet::LoadScene srv;
  srv.request.path = "stereo_box_10cm.yaml";
  ASSERT_TRUE(load.call(srv) && srv.response.success) << srv.response.message;
  const ros::Time loaded = ros::Time::now();
  BoxCheck at10 = checkBox({0.635, -0.015, 0.75}, {0.695, 0.045, 0.969}, loaded + ros::Duration(0.5));
  ASSERT_GT(at10.box_pixels, 2000);
  const double valid10 = static_cast<double>(at10.valid) / at10.box_pixels;
  EXPECT_GE(valid10, 0.5) << "at 10 cm the cloud still exists";
  EXPECT_LE(at10.median_error, 0.002);
  RecordProperty("valid_permille_10cm", static_cast<int>(valid10 * 1000));
  RecordProperty("median_error_um_10cm", static_cast<int>(at10.median_error * 1e6));
}

TEST(GripperStereoChain, CroppedCloudKeepsThePlannersBoxThinned) {
  ros::NodeHandle nh;
  const auto cropped =
      ros::topic::waitForMessage<sensor_msgs::PointCloud2>("gripper_stereo/points2_cropped", nh, ros::Duration(60));
  ASSERT_TRUE(cropped) << "no cropped cloud";
  ASSERT_GT(cropped->width * cropped->height, 500u);
  EXPECT_EQ(cropped->height, 1u);
  static tf2_ros::Buffer buffer;
  static tf2_ros::TransformListener listener(buffer);
  const Eigen::Isometry3d palm_camera = tf2::transformToEigen(
      buffer.lookupTransform("r_gripper_palm_link", cropped->header.frame_id, ros::Time(0), ros::Duration(5.0)));
  // The default box (stereo_cloud's crop_min / crop_max) in the palm frame, and the voxel size (2 mm): no two points
  // closer than a voxel's diagonal apart in the same voxel.
  std::set<std::tuple<int, int, int>> voxels;
  size_t outside = 0, shared = 0;
  for (size_t i = 0; i < cropped->width; ++i) {
    float xyz[3];
    std::memcpy(xyz, &cropped->data[i * cropped->point_step], sizeof(xyz));
    const Eigen::Vector3d q = palm_camera * Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    outside += q.x() < -1e-4 || q.x() > 0.4501 || std::abs(q.y()) > 0.2001 || std::abs(q.z()) > 0.2001;
    shared += !voxels
                   .insert({static_cast<int>(std::floor(xyz[0] / 0.002)), static_cast<int>(std::floor(xyz[1] / 0.002)),
                            static_cast<int>(std::floor(xyz[2] / 0.002))})
                   .second;
  }
  EXPECT_EQ(outside, 0u) << "points outside the crop box";
  EXPECT_LT(shared, cropped->width / 20) << "the voxel filter leaves about one point per 2 mm voxel";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "gripper_stereo_chain_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
