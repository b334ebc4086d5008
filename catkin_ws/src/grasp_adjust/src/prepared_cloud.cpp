#include "grasp_adjust/prepared_cloud.h"

#include <pcl/common/transforms.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace grasp_adjust {

namespace {
bool finitePoint(const pcl::PointNormal& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

PreparedCloud::PreparedCloud(const pcl::PointCloud<pcl::PointNormal>& world_cloud, const PrepareParams& params,
                             bool has_table, double table_height, const Region& region)
    : has_table_(has_table), table_height_(table_height) {
  stats_.input_points = world_cloud.size();
  const float floor_z = has_table ? static_cast<float>(table_height + params.table_margin) : -1e9f;
  pcl::PointCloud<pcl::PointNormal>::Ptr kept(new pcl::PointCloud<pcl::PointNormal>);
  kept->reserve(world_cloud.size());
  for (const pcl::PointNormal& p : world_cloud) {
    if (!finitePoint(p)) continue;
    ++stats_.finite_points;
    if (p.z <= floor_z) continue;
    ++stats_.above_table;
    if (p.x < region.min.x() || p.y < region.min.y() || p.z < region.min.z() || p.x > region.max.x() ||
        p.y > region.max.y() || p.z > region.max.z()) {
      continue;
    }
    kept->push_back(p);
  }
  stats_.in_region = kept->size();

  pcl::PointCloud<pcl::PointNormal>::Ptr filtered = kept;
  if (params.voxel_size > 0.0 && !kept->empty()) {
    filtered.reset(new pcl::PointCloud<pcl::PointNormal>);
    pcl::VoxelGrid<pcl::PointNormal> grid;
    grid.setInputCloud(kept);
    const float leaf = static_cast<float>(params.voxel_size);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(*filtered);
  }

  if (params.outlier_min_neighbours > 0 && !filtered->empty()) {
    pcl::PointCloud<pcl::PointNormal>::Ptr dense(new pcl::PointCloud<pcl::PointNormal>);
    pcl::RadiusOutlierRemoval<pcl::PointNormal> outliers;
    outliers.setInputCloud(filtered);
    outliers.setRadiusSearch(params.outlier_radius);
    outliers.setMinNeighborsInRadius(params.outlier_min_neighbours);
    outliers.filter(*dense);
    stats_.outliers = filtered->size() - dense->size();
    filtered = dense;
  }

  std::vector<Eigen::Vector3f> points, normals;
  points.reserve(filtered->size());
  normals.reserve(filtered->size());
  for (const pcl::PointNormal& p : *filtered) {
    Eigen::Vector3f n(p.normal_x, p.normal_y, p.normal_z);
    // Voxel averaging shortens normals; a voxel that held a NaN normal stays NaN and then adds nothing to the
    // normals feature (the other features only need the position).
    const float len = n.norm();
    if (std::isfinite(len) && len > 1e-6f) {
      n /= len;
    } else {
      n.setConstant(std::numeric_limits<float>::quiet_NaN());
    }
    points.emplace_back(p.x, p.y, p.z);
    normals.push_back(n);
  }
  stats_.output_points = points.size();
  buildIndex(points, normals, params.index_resolution);
}

void PreparedCloud::buildIndex(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& normals,
                               double resolution) {
  std::vector<float> x(points.size()), y(points.size()), z(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    x[i] = points[i].x();
    y[i] = points[i].y();
    z[i] = points[i].z();
  }
  // At most 2^22 cells, so an odd wide cloud cannot exhaust memory.
  std::vector<uint32_t> order;
  grid_.build(points.size(), x.data(), y.data(), z.data(), static_cast<float>(resolution), size_t{1} << 22, order);
  points_.resize(points.size());
  normals_.resize(points.size());
  for (auto& a : soa_) a.resize(points.size());
  for (size_t slot = 0; slot < order.size(); ++slot) {
    points_[slot] = points[order[slot]];
    normals_[slot] = normals[order[slot]];
    for (int a = 0; a < 3; ++a) {
      soa_[a][slot] = points_[slot][a];
      soa_[3 + a][slot] = normals_[slot][a];
    }
  }
}

float sampleSpacing(const pcl::PointCloud<pcl::PointXYZ>& c) {
  if (c.height < 2 || c.width < 2) return 0.f;
  std::vector<float> d;
  const uint32_t row_step = std::max(1u, c.height / 32), col_step = std::max(1u, c.width / 64);
  for (uint32_t v = 0; v < c.height; v += row_step) {
    for (uint32_t u = 0; u + 1 < c.width; u += col_step) {
      const pcl::PointXYZ& p = c.at(u, v);
      const pcl::PointXYZ& q = c.at(u + 1, v);
      if (!std::isfinite(p.z) || !std::isfinite(q.z)) continue;
      if (std::abs(p.z - q.z) > 0.01f * std::abs(p.z)) continue;  // a depth edge, not the surface spacing
      d.push_back(std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z)));
    }
  }
  if (d.empty()) return 0.f;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

int normalStride(const pcl::PointCloud<pcl::PointXYZ>& cloud, const PrepareParams& params) {
  if (cloud.height < 2 || cloud.width < 2 || params.max_normal_stride <= 1 || params.voxel_size <= 0) return 1;
  const float spacing = sampleSpacing(cloud);
  return spacing > 0 ? std::clamp(static_cast<int>(params.voxel_size / spacing), 1, params.max_normal_stride) : 1;
}

pcl::PointCloud<pcl::PointNormal>::Ptr computeNormals(const pcl::PointCloud<pcl::PointXYZ>& full,
                                                      const PrepareParams& params, const Eigen::Vector3f& viewpoint,
                                                      int stride) {
  pcl::PointCloud<pcl::Normal> normals;
  const bool organised = full.height > 1 && full.width > 1;
  pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
  if (stride <= 0) stride = normalStride(full, params);
  if (organised && stride > 1) {
    input->width = (full.width + stride - 1) / stride;
    input->height = (full.height + stride - 1) / stride;
    input->is_dense = false;
    input->resize(static_cast<size_t>(input->width) * input->height);
    for (uint32_t v = 0; v < input->height; ++v) {
      for (uint32_t u = 0; u < input->width; ++u) input->at(u, v) = full.at(u * stride, v * stride);
    }
  } else {
    *input = full;
  }
  const pcl::PointCloud<pcl::PointXYZ>& cloud = *input;
  // PCL's integral-image estimator leaves a border of the smoothing size without normals on every side; on an image
  // narrower than the border its border pass writes outside the output (a crash, seen with 8 x 6), and under twice
  // the border it gives no normal at all. Such clouds (tiny ones; crops at an image corner) take the k-neighbours path.
  const uint32_t min_side = 2 * static_cast<uint32_t>(std::max(0.f, params.normal_smoothing_size)) + 2;
  if (organised && cloud.width >= min_side && cloud.height >= min_side) {
    // One estimator per thread, kept between calls on images of one size: its integral images (several MB) are then
    // reused instead of freshly mapped and page-faulted at every cloud (a fifth of the normals' time went to the
    // kernel's page faults). A new one for another size: PCL 1.13's IntegralImage2D::setInput keeps its old width and
    // height when a smaller image fits its buffers and then reads past the end of the smaller input (it crashed the
    // pipeline's nodelet manager; test Prepare.NormalsOfASmallerImageAfterALargerOneOnTheSameThread).
    using Estimator = pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>;
    struct CachedEstimator {
      std::unique_ptr<Estimator> estimator;
      uint32_t width = 0, height = 0;
    };
    thread_local CachedEstimator cached;
    if (!cached.estimator || cached.width != cloud.width || cached.height != cloud.height) {
      cached.estimator = std::make_unique<Estimator>();
      cached.width = cloud.width;
      cached.height = cloud.height;
    }
    Estimator& ne = *cached.estimator;
    ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
    ne.setMaxDepthChangeFactor(params.normal_max_depth_change);
    ne.setNormalSmoothingSize(params.normal_smoothing_size);
    ne.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
    ne.setInputCloud(input);
    ne.compute(normals);
  } else {
    // NormalEstimationOMP needs finite input: estimate on the finite subset and scatter back.
    pcl::Indices finite;
    for (size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud[i];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite.push_back(static_cast<int>(i));
    }
    normals.resize(cloud.size());
    for (auto& n : normals)
      n.normal_x = n.normal_y = n.normal_z = n.curvature = std::numeric_limits<float>::quiet_NaN();
    if (finite.size() > static_cast<size_t>(params.normal_k)) {
      pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(
          static_cast<unsigned>(std::max(0, params.normal_threads)));
      ne.setInputCloud(input);
      ne.setIndices(pcl::IndicesPtr(new pcl::Indices(finite)));
      ne.setKSearch(params.normal_k);
      ne.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
      pcl::PointCloud<pcl::Normal> subset;
      ne.compute(subset);
      for (size_t k = 0; k < finite.size(); ++k) normals[finite[k]] = subset[k];
    }
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->resize(cloud.size());
  out->width = cloud.width;
  out->height = cloud.height;
  out->is_dense = false;
  for (size_t i = 0; i < cloud.size(); ++i) {
    pcl::PointNormal& o = (*out)[i];
    o.x = cloud[i].x;
    o.y = cloud[i].y;
    o.z = cloud[i].z;
    o.normal_x = normals[i].normal_x;
    o.normal_y = normals[i].normal_y;
    o.normal_z = normals[i].normal_z;
    o.curvature = normals[i].curvature;
  }
  return out;
}

PreparedCloud::Ptr prepareCloud(const pcl::PointCloud<pcl::PointXYZ>& sensor_cloud,
                                const Eigen::Isometry3f& world_from_sensor, const PrepareParams& params, bool has_table,
                                double table_height, const Region& region) {
  const auto prepare = [&](const pcl::PointCloud<pcl::PointXYZ>& sensor, int stride) {
    const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals =
        computeNormals(sensor, params, Eigen::Vector3f::Zero(), stride);
    pcl::PointCloud<pcl::PointNormal> world;
    pcl::transformPointCloudWithNormals(*with_normals, world, world_from_sensor.matrix());
    return std::make_shared<PreparedCloud>(world, params, has_table, table_height, region);
  };
  const uint32_t width = sensor_cloud.width, height = sensor_cloud.height;
  if (!params.crop_image || width < 2 || height < 2) return prepare(sensor_cloud, 0);

  // Organised: one pass over the strided samples gives the counts the whole image would, and the image rectangle
  // of the samples in the region (grown by a millimetre: the transform here may round differently from PCL's).
  const int stride = normalStride(sensor_cloud, params);
  const float floor_z = has_table ? static_cast<float>(table_height + params.table_margin) : -1e9f;
  const Eigen::Vector3f lo = region.min - Eigen::Vector3f::Constant(1e-3f);
  const Eigen::Vector3f hi = region.max + Eigen::Vector3f::Constant(1e-3f);
  size_t finite = 0, above = 0;
  int64_t u0 = width, u1 = -1, v0 = height, v1 = -1;
  for (uint32_t v = 0; v < height; v += stride) {
    for (uint32_t u = 0; u < width; u += stride) {
      const pcl::PointXYZ& p = sensor_cloud.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      ++finite;
      const Eigen::Vector3f w = world_from_sensor * p.getVector3fMap();
      if (w.z() <= floor_z) continue;
      ++above;
      if ((w.array() < lo.array()).any() || (w.array() > hi.array()).any()) continue;
      u0 = std::min<int64_t>(u0, u);
      u1 = std::max<int64_t>(u1, u);
      v0 = std::min<int64_t>(v0, v);
      v1 = std::max<int64_t>(v1, v);
    }
  }
  std::shared_ptr<PreparedCloud> out;
  if (u1 < 0) {
    out = std::make_shared<PreparedCloud>(pcl::PointCloud<pcl::PointNormal>(), params, has_table, table_height, region);
  } else {
    // The smoothing window (in strided samples) and two more on every side: the normals of the region's samples
    // see the same neighbourhood, depth edges included, as on the whole image. Multiples of the stride keep the
    // samples those of the whole image.
    const int64_t margin = (static_cast<int64_t>(std::ceil(params.normal_smoothing_size)) + 2) * stride;
    u0 = std::max<int64_t>(0, u0 - margin);
    v0 = std::max<int64_t>(0, v0 - margin);
    u1 = std::min<int64_t>(width - 1, u1 + margin);
    v1 = std::min<int64_t>(height - 1, v1 + margin);
    // Thread-local: the rectangle's buffer is reused from cloud to cloud, not mapped afresh.
    thread_local pcl::PointCloud<pcl::PointXYZ> sub;
    sub.resize(static_cast<size_t>(u1 - u0 + 1) * (v1 - v0 + 1));
    sub.width = static_cast<uint32_t>(u1 - u0 + 1);
    sub.height = static_cast<uint32_t>(v1 - v0 + 1);
    sub.is_dense = false;
    for (int64_t v = v0; v <= v1; ++v)
      std::copy_n(&sensor_cloud.at(static_cast<int>(u0), static_cast<int>(v)), sub.width,
                  &sub.at(0, static_cast<int>(v - v0)));
    out = prepare(sub, stride);
  }
  // The counts of the whole image, as without the rectangle.
  out->stats_.input_points = static_cast<size_t>((width + stride - 1) / stride) * ((height + stride - 1) / stride);
  out->stats_.finite_points = finite;
  out->stats_.above_table = above;
  return out;
}

size_t removeHandPoints(pcl::PointCloud<pcl::PointXYZ>& cloud, const GripperModel& model,
                        const Eigen::Isometry3f& gripper_from_sensor, float padding) {
  const std::array<Box, 3> hand{model.box(BoxId::kPalm).inflated(padding),
                                model.box(BoxId::kLeftFinger).inflated(padding),
                                model.box(BoxId::kRightFinger).inflated(padding)};
  // Lines of sight through the hand: the camera cannot see past its own palm and fingers, so a point behind them is
  // a false match. The open fingertips lie nearer than the disparity range reaches (8.6 cm), and their pixels match
  // at wrong disparities. Measured at the basin's top pregrasp with the soup can 10 cm towards the robot: 864 such
  // points in blobs 1-4 cm above the fingertips' level, over the can, and the global search found no grasp free of
  // them (every trial at 10-14 cm that way). What hides them is the links' true extent (GripperModel::sightBox),
  // unpadded: the collision boxes are wider than the real hand (the palm by 3 cm on each side, the fingers by up to
  // 1.8 cm), and the surfaces the camera sees beside the real links are real. A box holding the sensor would hide
  // everything: it is left out.
  const Eigen::Vector3f eye = gripper_from_sensor.translation();
  // Per occluding box, its corners relative to the eye: the slab test's (min - a) and (max - a).
  std::array<Box, 3> occluders;
  size_t n_occluders = 0;
  for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
    const Box& b = model.sightBox(id);
    if (!b.contains(eye)) occluders[n_occluders++] = Box{b.min - eye, b.max - eye};
  }
  // Blocks of points in structure-of-arrays form, each test a branch-free loop over the block, so that the compiler
  // vectorises them (SSE: four points per instruction). The arithmetic is Box::contains' and Box::intersectsSegment's,
  // so the points removed are the same (gtest PreparedCloud.HandFilterMatchesThePerPointTests). Measured on the
  // benchmark's 307 k points: 1.74 ms; a loop over points calling those two took 4.39 ms.
  constexpr size_t kBlock = 256;
  constexpr float kMax = std::numeric_limits<float>::max();
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Matrix3f r = gripper_from_sensor.linear();
  const Eigen::Vector3f t = gripper_from_sensor.translation();
  std::array<float, kBlock> gx, gy, gz, ix, iy, iz;
  std::array<int32_t, kBlock> finite, hidden;
  size_t removed = 0;
  for (size_t begin = 0; begin < cloud.size(); begin += kBlock) {
    const size_t n = std::min(kBlock, cloud.size() - begin);
    pcl::PointXYZ* const pts = &cloud[begin];
    for (size_t i = 0; i < n; ++i) {
      const float x = pts[i].x, y = pts[i].y, z = pts[i].z;
      finite[i] = (std::abs(x) <= kMax) & (std::abs(y) <= kMax) & (std::abs(z) <= kMax);
      gx[i] = r(0, 0) * x + r(0, 1) * y + r(0, 2) * z + t.x();
      gy[i] = r(1, 0) * x + r(1, 1) * y + r(1, 2) * z + t.y();
      gz[i] = r(2, 0) * x + r(2, 1) * y + r(2, 2) * z + t.z();
      ix[i] = 1.f / (gx[i] - eye.x());
      iy[i] = 1.f / (gy[i] - eye.y());
      iz[i] = 1.f / (gz[i] - eye.z());
      hidden[i] = 0;
    }
    for (const Box& b : hand) {
      for (size_t i = 0; i < n; ++i) {
        hidden[i] |= (gx[i] >= b.min.x()) & (gx[i] <= b.max.x()) & (gy[i] >= b.min.y()) & (gy[i] <= b.max.y()) &
                     (gz[i] >= b.min.z()) & (gz[i] <= b.max.z());
      }
    }
    for (size_t k = 0; k < n_occluders; ++k) {
      const Eigen::Vector3f lo = occluders[k].min, hi = occluders[k].max;
      for (size_t i = 0; i < n; ++i) {
        const float x0 = lo.x() * ix[i], x1 = hi.x() * ix[i], y0 = lo.y() * iy[i], y1 = hi.y() * iy[i];
        const float z0 = lo.z() * iz[i], z1 = hi.z() * iz[i];
        const float t_in = std::max(std::max(std::max(0.f, std::min(x0, x1)), std::min(y0, y1)), std::min(z0, z1));
        const float t_out = std::min(std::min(std::min(1.f, std::max(x0, x1)), std::max(y0, y1)), std::max(z0, z1));
        hidden[i] |= t_in <= t_out;
      }
    }
    for (size_t i = 0; i < n; ++i) {
      if (finite[i] & hidden[i]) {
        pts[i].x = pts[i].y = pts[i].z = kNaN;
        ++removed;
      }
    }
  }
  return removed;
}

}  // namespace grasp_adjust
