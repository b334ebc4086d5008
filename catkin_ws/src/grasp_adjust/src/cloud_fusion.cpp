#include "grasp_adjust/cloud_fusion.h"

#include "grasp_adjust/prepared_cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {
// Marks of the dense grid insert() deduplicates voxels in.
constexpr std::uint8_t kFree = 1, kOccupied = 2, kEndpoint = 4;
// Largest grid insert() allocates (bytes); a cloud whose rays span more (a far sensor with a long range at a fine
// resolution) goes through OctoMap's own insertion.
constexpr size_t kMaxGridCells = size_t(1) << 26;
}  // namespace

std::vector<Eigen::Vector3f> mapPoints(pcl::PointCloud<pcl::PointXYZ>& sensor_cloud,
                                       const Eigen::Isometry3f& map_from_sensor, const GripperModel* hand,
                                       const Eigen::Isometry3f& hand_from_sensor, float padding) {
  if (hand) removeHandPoints(sensor_cloud, *hand, hand_from_sensor, padding);
  std::vector<Eigen::Vector3f> points;
  points.reserve(sensor_cloud.size());
  for (const auto& p : sensor_cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      points.push_back(map_from_sensor * Eigen::Vector3f(p.x, p.y, p.z));
  return points;
}

InsertStats CloudFusion::insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin,
                                double max_range) {
  InsertStats stats;
  if (!origin.allFinite()) return stats;
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  octomap::OcTreeKey origin_key;
  if (!tree_->coordToKeyChecked(o, origin_key)) return stats;
  octomap::Pointcloud scan;
  scan.reserve(points.size());
  std::vector<octomap::OcTreeKey> keys;
  keys.reserve(points.size());
  // The rays' bounding box in key space: every ray stays within the box of its two end voxels.
  unsigned lo[3] = {origin_key[0], origin_key[1], origin_key[2]}, hi[3] = {origin_key[0], origin_key[1], origin_key[2]};
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    ++stats.points_in;
    const octomap::point3d q(p.x(), p.y(), p.z());
    // Keep far points (they clear their ray up to max_range) but only workspace ones.
    octomap::OcTreeKey k;
    if (!inWorkspace(q) || !tree_->coordToKeyChecked(q, k)) continue;
    scan.push_back(q);
    keys.push_back(k);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min<unsigned>(lo[a], k[a]);
      hi[a] = std::max<unsigned>(hi[a], k[a]);
    }
    if ((q - o).norm() <= max_range) ++stats.points_used;
  }
  if (scan.size() == 0) return stats;
  for (int a = 0; a < 3; ++a) {  // one voxel of margin: a ray may overshoot its end voxel by one through rounding
    lo[a] = lo[a] > 0 ? lo[a] - 1 : 0;
    hi[a] = std::min<unsigned>(hi[a] + 1, std::numeric_limits<octomap::key_type>::max());
  }
  const size_t nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
  if (nx * ny * nz > kMaxGridCells) {
    tree_->insertPointCloud(scan, o, max_range, false, params_.merge_duplicates);
    stats.voxels_updated = scan.size();  // an estimate: OctoMap does not say
    return stats;
  }
  if (grid_.size() < nx * ny * nz) grid_.resize(nx * ny * nz, 0);
  const size_t stride[3] = {1, nx, nx * ny};
  auto index = [&](const octomap::OcTreeKey& k) {
    return (k[0] - lo[0]) * stride[0] + (k[1] - lo[1]) * stride[1] + (k[2] - lo[2]) * stride[2];
  };
  auto inBox = [&](const octomap::OcTreeKey& k) {
    return k[0] >= lo[0] && k[0] <= hi[0] && k[1] >= lo[1] && k[1] <= hi[1] && k[2] >= lo[2] && k[2] <= hi[2];
  };
  // Sets @p bit in the cell at @p i; true if it was not set.
  auto mark = [&](size_t i, std::uint8_t bit) {
    std::uint8_t& cell = grid_[i];
    const bool first = !(cell & bit);
    cell |= bit;
    return first;
  };
  const double resolution = tree_->getResolution();
  // Amanatides & Woo's voxel walk from the origin's voxel to the one before @p end's, step for step OctoMap's
  // computeRayKeys (the same arithmetic, so the same voxels: the tests compare the maps), marking the grid as it
  // goes with an incremental index instead of filling a KeyRay and hashing its keys.
  auto castRay = [&](const octomap::point3d& end) {
    octomap::OcTreeKey key_end;
    if (!tree_->coordToKeyChecked(end, key_end) || key_end == origin_key) return;
    octomap::OcTreeKey current = origin_key;
    size_t i = index(current);
    mark(i, kFree);
    octomap::point3d direction = end - o;
    const float length = static_cast<float>(direction.norm());
    direction /= length;
    // Per axis: step (-1, 0, 1), ray parameter of the next voxel border, its increment, the grid index's increment.
    // Scalars rather than arrays indexed by the axis: the walk keeps them in registers (a quarter
    // less time for the insertion than with OctoMap's computeRayKeys).
    int step[3];
    double t[3], dt[3];
    for (int a = 0; a < 3; ++a) {
      step[a] = direction(a) > 0.0 ? 1 : (direction(a) < 0.0 ? -1 : 0);
      if (step[a] != 0) {
        double border = tree_->keyToCoord(current[a]);
        border += static_cast<float>(step[a] * resolution * 0.5);
        t[a] = (border - o(a)) / direction(a);
        dt[a] = resolution / std::fabs(direction(a));
      } else {
        t[a] = dt[a] = std::numeric_limits<double>::max();
      }
    }
    double tx = t[0], ty = t[1], tz = t[2];
    const double dtx = dt[0], dty = dt[1], dtz = dt[2];
    const size_t ix = step[0] >= 0 ? stride[0] : -stride[0], iy = step[1] >= 0 ? stride[1] : -stride[1],
                 iz = step[2] >= 0 ? stride[2] : -stride[2];
    const unsigned end_x = key_end[0], end_y = key_end[1], end_z = key_end[2];
    unsigned kx = current[0], ky = current[1], kz = current[2];
    for (;;) {
      // Advance along the axis whose border comes first (ties as OctoMap: z, then y).
      if (tx < ty && tx < tz) {
        kx += step[0];
        tx += dtx;
        i += ix;
        if (kx < lo[0] || kx > hi[0]) return;  // cannot happen (the box holds both ends); defensive
      } else if (!(tx < ty) && ty < tz) {
        ky += step[1];
        ty += dty;
        i += iy;
        if (ky < lo[1] || ky > hi[1]) return;
      } else {
        kz += step[2];
        tz += dtz;
        i += iz;
        if (kz < lo[2] || kz > hi[2]) return;
      }
      if (kx == end_x && ky == end_y && kz == end_z) return;
      // Past the end point without meeting its voxel (rounding): the ray is done, as in OctoMap.
      if (std::min(std::min(tx, ty), tz) > length) return;
      mark(i, kFree);
    }
  };
  // Rays to each point, or (merged) to the centre of each voxel holding points, as OctoMap's discretised insertion.
  octomap::Pointcloud merged;
  if (params_.merge_duplicates) {
    merged.reserve(scan.size());
    for (const octomap::OcTreeKey& k : keys)
      if (mark(index(k), kEndpoint)) merged.push_back(tree_->keyToCoord(k));
  }
  const octomap::Pointcloud& ends = params_.merge_duplicates ? merged : scan;
  for (size_t i = 0; i < ends.size(); ++i) {
    const octomap::point3d& p = ends[i];
    const bool in_range = (p - o).norm() <= max_range;
    const octomap::point3d end = in_range ? p : o + (p - o).normalized() * static_cast<float>(max_range);
    castRay(end);
    octomap::OcTreeKey k;
    if (in_range && tree_->coordToKeyChecked(p, k) && inBox(k)) mark(index(k), kOccupied);
  }
  // One update per voxel; an occupied endpoint wins over rays passing through its voxel. The grid is read in its
  // memory order (x fastest): neighbouring voxels share their path down the tree, so the updates stay in cache
  // (the insertion takes a quarter less time than in ray order); reading it also sets it back to zero for the next
  // insertion.
  for (size_t z = 0; z < nz; ++z)
    for (size_t y = 0; y < ny; ++y) {
      std::uint8_t* row = grid_.data() + z * stride[2] + y * stride[1];
      for (size_t x = 0; x < nx; ++x) {
        if (row[x] == 0) continue;
        const octomap::OcTreeKey k(lo[0] + x, lo[1] + y, lo[2] + z);
        if (row[x] & kOccupied) {
          tree_->updateNode(k, true, true);
          ++stats.voxels_updated;
        } else if (row[x] & kFree) {
          tree_->updateNode(k, false, true);
          ++stats.voxels_updated;
        }
        row[x] = 0;
      }
    }
  tree_->updateInnerOccupancy();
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
