/**
 * @file cloud.h
 * @brief Disparity to an organised xyz + rgb cloud (the layout of stereo_image_proc's points2), and the planner's
 * cropped, voxel-filtered copy.
 */
#pragma once

#include "gripper_stereo_driver/rectifier.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace gripper_stereo_driver {

/// One point of the organised cloud: 16 bytes, fields x, y, z, rgb (float32 each; rgb packs 0x00RRGGBB).
struct CloudPoint {
  float x, y, z, rgb;
};
static_assert(sizeof(CloudPoint) == 16, "PointCloud2 layout: point_step 16");

/// Depth limits of the organised cloud (m); points outside become NaN.
struct CloudLimits {
  double min_depth = 0.0;   ///< m; 0: no limit
  double max_depth = 10.0;  ///< m; beyond this a disparity is mostly noise for a 30 mm baseline
};

/**
 * @brief Writes width x height points to @p out: for every pixel with a valid disparity (CV_32FC1 in px as in
 * stereo_msgs/DisparityImage; values below @p min_valid or non-finite are invalid) its 3D point in the rectified left
 * optical frame, otherwise NaN. Colour comes from @p colour (bgr8 or mono8 of the same size; empty: white).
 * Returns the number of valid points.
 */
int disparityToCloud(const cv::Mat& disparity, float min_valid, const StereoCalibration& stereo, const cv::Mat& colour,
                     const CloudLimits& limits, CloudPoint* out);

/// Fixed-point disparities (CV_16S, 1/16 px; values <= @p invalid are invalid) to CV_32FC1 px, invalid -> -1.
void disparityToFloat(const cv::Mat& fixed_point, short invalid, cv::Mat& out);

/// Box in a frame of our choice (e.g. in front of the gripper), plus the voxel size of the planner's cloud.
struct CropBox {
  Eigen::Vector3f min = Eigen::Vector3f(-0.05f, -0.15f, -0.15f);  ///< m
  Eigen::Vector3f max = Eigen::Vector3f(0.35f, 0.15f, 0.15f);     ///< m
  double voxel_size = 0.002;                                      ///< m; 0: no voxel filter
  std::string validate() const;
};

/**
 * @brief The finite points of @p cloud (in the camera frame) whose position, mapped by @p camera_to_box, lies in
 * @p box, voxel-filtered (PCL's VoxelGrid: centroid per voxel, colour averaged), still in the camera frame.
 */
std::vector<CloudPoint> cropAndFilter(const CloudPoint* cloud, size_t count, const Eigen::Isometry3f& camera_to_box,
                                      const CropBox& box);

}  // namespace gripper_stereo_driver
