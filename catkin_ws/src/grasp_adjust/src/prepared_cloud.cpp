#include "grasp_adjust/prepared_cloud.h"

#include <pcl/common/transforms.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>

namespace grasp_adjust {

namespace {
bool finitePoint(const pcl::PointNormal& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

PreparedCloud::PreparedCloud(const pcl::PointCloud<pcl::PointNormal>& world_cloud, const PrepareParams& params,
                             bool has_table, double table_height, const Region& region)
    : xyz_(new pcl::PointCloud<pcl::PointXYZ>), has_table_(has_table), table_height_(table_height) {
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

  points_.reserve(filtered->size());
  normals_.reserve(filtered->size());
  xyz_->reserve(filtered->size());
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
    points_.emplace_back(p.x, p.y, p.z);
    normals_.push_back(n);
    xyz_->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }
  stats_.output_points = points_.size();
  octree_ =
      std::make_unique<pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>>(std::max(1e-3, params.index_resolution));
  if (!xyz_->empty()) {
    octree_->setInputCloud(xyz_);
    octree_->addPointsFromInputCloud();
  }
}

void PreparedCloud::boxSearch(const Eigen::Vector3f& min, const Eigen::Vector3f& max, std::vector<int>& indices) const {
  indices.clear();
  if (xyz_->empty()) return;
  pcl::Indices found;
  octree_->boxSearch(min, max, found);
  indices.assign(found.begin(), found.end());
  std::sort(indices.begin(), indices.end());
}

pcl::PointCloud<pcl::PointNormal>::Ptr computeNormals(const pcl::PointCloud<pcl::PointXYZ>& full,
                                                      const PrepareParams& params, const Eigen::Vector3f& viewpoint) {
  pcl::PointCloud<pcl::Normal> normals;
  const bool organised = full.height > 1 && full.width > 1;
  pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
  const int stride = std::max(1, params.normal_stride);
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
  if (organised) {
    pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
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
  const pcl::PointCloud<pcl::PointNormal>::Ptr with_normals = computeNormals(sensor_cloud, params);
  pcl::PointCloud<pcl::PointNormal> world;
  pcl::transformPointCloudWithNormals(*with_normals, world, world_from_sensor.matrix());
  return std::make_shared<const PreparedCloud>(world, params, has_table, table_height, region);
}

}  // namespace grasp_adjust
