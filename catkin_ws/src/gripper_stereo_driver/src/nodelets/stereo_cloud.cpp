#include "stereo_cloud.h"

#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/image_encodings.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cstring>

namespace gripper_stereo_driver {

namespace {

Eigen::Vector3f vectorParam(ros::NodeHandle& pnh, const std::string& name, const Eigen::Vector3f& fallback) {
  std::vector<double> v;
  if (!pnh.getParam(name, v)) return fallback;
  if (v.size() != 3) {
    ROS_ERROR("%s/%s must be a list of 3 numbers; using the default", pnh.getNamespace().c_str(), name.c_str());
    return fallback;
  }
  return Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
}

/// A PointCloud2 with fields x, y, z, rgb (float32, offsets 0, 4, 8, 12), the layout stereo_image_proc publishes.
sensor_msgs::PointCloud2Ptr newCloud(const std_msgs::Header& header, uint32_t width, uint32_t height) {
  sensor_msgs::PointCloud2Ptr c(new sensor_msgs::PointCloud2);
  c->header = header;
  c->width = width;
  c->height = height;
  const char* names[4] = {"x", "y", "z", "rgb"};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c->fields.push_back(f);
  }
  c->is_bigendian = false;
  c->point_step = sizeof(CloudPoint);
  c->row_step = c->point_step * width;
  c->is_dense = false;
  c->data.resize(static_cast<size_t>(c->row_step) * height);
  return c;
}

}  // namespace

StereoCloud::StereoCloud(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      inputs_(nh,
              {pnh.param("use_color", true) ? "left/image_rect_color" : "left/image_rect", "left/camera_info",
               "right/camera_info", "disparity"},
              checkedParam(
                  pnh, "queue_size", 5, [](int q) { return q > 0; }, "positive"),
              checkedParam(
                  pnh, "max_stamp_difference", 0.001, [](double d) { return d >= 0; }, ">= 0"),
              "stereo_cloud",
              [this](const auto& i, const auto& li, const auto& ri, const auto& d) { process(i, li, ri, d); }),
      updater_(nh, pnh) {
  // m: points nearer or farther than this are dropped (NaN); the gripper camera sees from 0.086 m.
  limits_.min_depth = checkedParam(
      pnh_, "min_depth", 0.05, [](double v) { return v >= 0; }, ">= 0");
  limits_.max_depth = checkedParam(
      pnh_, "max_depth", 2.0, [this](double v) { return v > limits_.min_depth; }, "> min_depth");
  // The planner's box, in crop_frame (m): in front of the palm, wide enough for the global search's 12 cm grid.
  crop_frame_ = pnh_.param<std::string>("crop_frame", "r_gripper_palm_link");
  box_.min = vectorParam(pnh_, "crop_min", Eigen::Vector3f(0.0f, -0.2f, -0.2f));
  box_.max = vectorParam(pnh_, "crop_max", Eigen::Vector3f(0.45f, 0.2f, 0.2f));
  box_.voxel_size = pnh_.param("voxel_size", 0.002);  // m, 0: no voxel filter
  const std::string box_error = box_.validate();
  if (!box_error.empty()) {
    ROS_ERROR("stereo_cloud: %s; using the default box", box_error.c_str());
    box_ = CropBox();
  }
  tf_timeout_ = checkedParam(
      pnh_, "tf_timeout", 0.05, [](double v) { return v >= 0; }, ">= 0");  // s
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
  updater_.setHardwareID("gripper stereo");
  updater_.add("point cloud", this, &StereoCloud::diagnose);
  diagnostics_timer_ = startDiagnostics(nh_, updater_);
  auto status = [this](const ros::SingleSubscriberPublisher&) { connect(); };
  std::lock_guard<std::mutex> lock(connect_mutex_);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("points2", 2, status, status);
  cropped_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("points2_cropped", 2, status, status);
}

void StereoCloud::connect() {
  std::lock_guard<std::mutex> lock(connect_mutex_);
  if (cloud_pub_.getNumSubscribers() + cropped_pub_.getNumSubscribers() == 0) {
    inputs_.unsubscribe();
  } else {
    inputs_.subscribe();
  }
}

void StereoCloud::process(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& left_info,
                          const sensor_msgs::CameraInfoConstPtr& right_info,
                          const stereo_msgs::DisparityImageConstPtr& disparity) {
  std::lock_guard<std::mutex> lock(mutex_);
  namespace enc = sensor_msgs::image_encodings;
  StereoCalibration stereo;
  try {
    stereo = StereoCalibration::fromPair(toCalibration(*left_info), toCalibration(*right_info));
  } catch (const std::invalid_argument& e) {
    health_.fail(nh_, e.what());
    return;
  }
  std::string error;
  const cv::Mat d = viewOf(disparity->image, error);
  if (d.empty() || d.type() != CV_32FC1) {
    health_.fail(nh_, "disparity image: " + (error.empty() ? "must be 32FC1" : error));
    return;
  }
  cv::Mat colour = viewOf(*image, error);
  if (colour.empty() || colour.size() != d.size() || (image->encoding != enc::BGR8 && image->encoding != enc::MONO8)) {
    health_.fail(nh_, "colour image must be bgr8 or mono8 of the disparity's size (" + image->encoding + ")");
    return;
  }
  sensor_msgs::PointCloud2Ptr cloud = newCloud(disparity->header, d.cols, d.rows);
  CloudPoint* points = reinterpret_cast<CloudPoint*>(cloud->data.data());
  last_valid_ = disparityToCloud(d, disparity->min_disparity, stereo, colour, limits_, points);
  if (cloud_pub_.getNumSubscribers() > 0) cloud_pub_.publish(cloud);
  if (cropped_pub_.getNumSubscribers() > 0) {
    Eigen::Isometry3f camera_to_box;
    try {
      const geometry_msgs::TransformStamped t = tf_buffer_->lookupTransform(
          crop_frame_, disparity->header.frame_id, disparity->header.stamp, ros::Duration(tf_timeout_));
      camera_to_box = tf2::transformToEigen(t).cast<float>();
    } catch (const tf2::TransformException& e) {
      health_.fail(nh_, "no transform " + disparity->header.frame_id + " -> " + crop_frame_ +
                            " for the cropped cloud: " + e.what());
      return;
    }
    const std::vector<CloudPoint> kept =
        cropAndFilter(points, static_cast<size_t>(d.cols) * d.rows, camera_to_box, box_);
    sensor_msgs::PointCloud2Ptr cropped = newCloud(disparity->header, static_cast<uint32_t>(kept.size()), 1);
    cropped->is_dense = true;
    if (!kept.empty()) std::memcpy(cropped->data.data(), kept.data(), kept.size() * sizeof(CloudPoint));
    cropped_pub_.publish(cropped);
  }
  health_.succeeded();
}

void StereoCloud::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  health_.report(stat, "publishing clouds");
  inputs_.report(stat);
  stat.add("valid points (last cloud)", last_valid_);
}

}  // namespace gripper_stereo_driver
