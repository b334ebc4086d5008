#include "grasp_adjust/cloud_fusion.h"

#include <cmath>
#include <stdexcept>

namespace grasp_adjust {

std::string FusionParams::validate() const {
  if (!(resolution > 0.0005) || !(resolution < 1.0)) return "resolution must be within (0.5 mm, 1 m)";
  if (!workspace_min.allFinite() || !workspace_max.allFinite() ||
      (workspace_min.array() >= workspace_max.array()).any())
    return "workspace_min must be below workspace_max on every axis";
  if (!(probability_hit > 0.5 && probability_hit < 1)) return "probability_hit must be within (0.5, 1)";
  if (!(probability_miss > 0 && probability_miss < 0.5)) return "probability_miss must be within (0, 0.5)";
  return "";
}

CloudFusion::CloudFusion(const FusionParams& params) : params_(params) {
  const std::string error = params.validate();
  if (!error.empty()) throw std::invalid_argument(error);
  reset();
}

void CloudFusion::reset() {
  tree_ = std::make_unique<octomap::OcTree>(params_.resolution);
  tree_->setProbHit(params_.probability_hit);
  tree_->setProbMiss(params_.probability_miss);
}

bool CloudFusion::inWorkspace(const octomap::point3d& p) const {
  return p.x() >= params_.workspace_min.x() && p.y() >= params_.workspace_min.y() &&
         p.z() >= params_.workspace_min.z() && p.x() <= params_.workspace_max.x() &&
         p.y() <= params_.workspace_max.y() && p.z() <= params_.workspace_max.z();
}

InsertStats CloudFusion::insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin,
                                double max_range) {
  InsertStats stats;
  if (!origin.allFinite()) return stats;
  octomap::Pointcloud scan;
  scan.reserve(points.size());
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    ++stats.points_in;
    const octomap::point3d q(p.x(), p.y(), p.z());
    // Keep far points (they clear their ray up to max_range in insertPointCloud) but only workspace ones.
    if (!inWorkspace(q)) continue;
    scan.push_back(q);
    if ((q - o).norm() <= max_range) ++stats.points_used;
  }
  if (scan.size() > 0) tree_->insertPointCloud(scan, o, max_range, false, params_.merge_duplicates);
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it)
    if (tree_->isNodeOccupied(*it) && inWorkspace(it.getCoordinate())) ++stats.occupied_after;
  return stats;
}

std::vector<Eigen::Vector3f> CloudFusion::occupiedCentres() const {
  std::vector<Eigen::Vector3f> out;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    if (!inWorkspace(c)) continue;
    // A pruned leaf stands for a block of voxels: list each voxel so the cloud's density is uniform.
    const double size = it.getSize();
    const int n = static_cast<int>(std::lround(size / params_.resolution));
    const double first = -size / 2 + params_.resolution / 2;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          out.emplace_back(static_cast<float>(c.x() + first + i * params_.resolution),
                           static_cast<float>(c.y() + first + j * params_.resolution),
                           static_cast<float>(c.z() + first + k * params_.resolution));
  }
  return out;
}

bool CloudFusion::occupied(const Eigen::Vector3f& p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
  return n && tree_->isNodeOccupied(n);
}

bool CloudFusion::knownFree(const Eigen::Vector3f& p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
  return n && !tree_->isNodeOccupied(n);
}

void CloudFusion::clearBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max) {
  octomap::OcTreeKey lo, hi;
  if (!tree_->coordToKeyChecked(min.x(), min.y(), min.z(), lo) ||
      !tree_->coordToKeyChecked(max.x(), max.y(), max.z(), hi))
    return;
  // Every voxel of the box set to the free clamping bound, one by one at the finest level (OctoMap expands pruned
  // leaves that straddle the box, so nothing outside changes). Deleting the voxels instead (unknown) trips an
  // assertion in OctoMap 1.9's deleteNodeRecurs when a parent loses all its children.
  const float free = tree_->getClampingThresMinLog();
  for (unsigned x = lo[0]; x <= hi[0]; ++x)
    for (unsigned y = lo[1]; y <= hi[1]; ++y)
      for (unsigned z = lo[2]; z <= hi[2]; ++z) tree_->setNodeValue(octomap::OcTreeKey(x, y, z), free, true);
  tree_->updateInnerOccupancy();
}

bool CloudFusion::save(const std::string& path, std::string& error) const {
  if (!tree_->writeBinaryConst(path)) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace grasp_adjust
