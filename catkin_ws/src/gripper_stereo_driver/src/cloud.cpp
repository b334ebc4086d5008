#include "gripper_stereo_driver/cloud.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace gripper_stereo_driver {

namespace {
inline float packRgb(uint8_t r, uint8_t g, uint8_t b) {
  const uint32_t v = (static_cast<uint32_t>(r) << 16) | (static_cast<uint32_t>(g) << 8) | b;
  float f;
  std::memcpy(&f, &v, sizeof(f));
  return f;
}
}  // namespace

void disparityToFloat(const cv::Mat& fixed_point, short invalid, cv::Mat& out) {
  CV_Assert(fixed_point.type() == CV_16SC1);
  out.create(fixed_point.size(), CV_32FC1);
  for (int v = 0; v < fixed_point.rows; ++v) {
    const short* in = fixed_point.ptr<short>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < fixed_point.cols; ++u) o[u] = in[u] > invalid ? in[u] * (1.0f / 16) : -1.0f;
  }
}

int disparityToCloud(const cv::Mat& disparity, float min_valid, const StereoCalibration& s, const cv::Mat& colour,
                     const CloudLimits& limits, CloudPoint* out) {
  CV_Assert(disparity.type() == CV_32FC1);
  CV_Assert(colour.empty() ||
            (colour.size() == disparity.size() && (colour.type() == CV_8UC3 || colour.type() == CV_8UC1)));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float white = packRgb(255, 255, 255);
  // z = fx B / (d - (cx - cx')), x = (u - cx) z / fx, y = (v - cy) z / fy: per pixel one division, the rest is
  // precomputed per row and column.
  const float fb = static_cast<float>(s.fx * s.baseline), offset = static_cast<float>(s.cx - s.cx_right);
  const float inv_fx = static_cast<float>(1.0 / s.fx), inv_fy = static_cast<float>(1.0 / s.fy);
  const float zmin = static_cast<float>(limits.min_depth), zmax = static_cast<float>(limits.max_depth);
  std::vector<float> xs(disparity.cols);
  for (int u = 0; u < disparity.cols; ++u) xs[u] = (u - static_cast<float>(s.cx)) * inv_fx;
  // Colour source decided once: no calls inside the pixel loop (they made the compiler keep its constants on the
  // stack: the loop ran 2.5x slower).
  const int channels = colour.empty() ? 0 : colour.channels();
  int valid = 0;
  for (int v = 0; v < disparity.rows; ++v) {
    const float* d = disparity.ptr<float>(v);
    const uint8_t* c = channels ? colour.ptr<uint8_t>(v) : nullptr;
    const float yv = (v - static_cast<float>(s.cy)) * inv_fy;
    CloudPoint* row = out + static_cast<size_t>(v) * disparity.cols;
    for (int u = 0; u < disparity.cols; ++u) {
      const float disp = d[u] - offset;
      const float z = fb / disp;
      if (!(d[u] >= min_valid) || !(disp > 0) || !(z >= zmin) || !(z <= zmax)) {
        row[u] = {nan, nan, nan, nan};
        continue;
      }
      float rgb = white;
      if (channels == 3) {
        rgb = packRgb(c[3 * u + 2], c[3 * u + 1], c[3 * u]);
      } else if (channels == 1) {
        rgb = packRgb(c[u], c[u], c[u]);
      }
      row[u] = {xs[u] * z, yv * z, z, rgb};
      ++valid;
    }
  }
  return valid;
}

std::string CropBox::validate() const {
  if (!min.allFinite() || !max.allFinite()) return "crop box has non-finite bounds";
  if ((min.array() >= max.array()).any()) return "crop box min must be below max on every axis";
  if (!(voxel_size >= 0) || !std::isfinite(voxel_size)) return "voxel_size must be >= 0";
  // PCL's VoxelGrid indexes voxels with 32-bit integers: refuse boxes it would overflow.
  if (voxel_size > 0 && ((max - min).cast<double>() / voxel_size).prod() > 2e9)
    return "voxel_size too small for the box";
  return "";
}

std::vector<CloudPoint> cropAndFilter(const CloudPoint* cloud, size_t count, const Eigen::Isometry3f& camera_to_box,
                                      const CropBox& box) {
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr inside(new pcl::PointCloud<pcl::PointXYZRGB>);
  inside->reserve(count / 4);
  for (size_t i = 0; i < count; ++i) {
    const CloudPoint& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector3f q = camera_to_box * Eigen::Vector3f(p.x, p.y, p.z);
    if ((q.array() < box.min.array()).any() || (q.array() > box.max.array()).any()) continue;
    pcl::PointXYZRGB o;
    o.x = p.x;
    o.y = p.y;
    o.z = p.z;
    std::memcpy(&o.rgb, &p.rgb, sizeof(float));
    inside->push_back(o);
  }
  pcl::PointCloud<pcl::PointXYZRGB> filtered;
  if (box.voxel_size > 0 && !inside->empty()) {
    pcl::VoxelGrid<pcl::PointXYZRGB> grid;
    grid.setInputCloud(inside);
    const float leaf = static_cast<float>(box.voxel_size);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(filtered);
  } else {
    filtered = *inside;
  }
  std::vector<CloudPoint> result;
  result.reserve(filtered.size());
  for (const auto& p : filtered) {
    CloudPoint c{p.x, p.y, p.z, 0};
    std::memcpy(&c.rgb, &p.rgb, sizeof(float));
    result.push_back(c);
  }
  return result;
}

}  // namespace gripper_stereo_driver
