/**
 * @file cell_grid.h
 * @brief Uniform 3D grid over a point set in compressed-row form, shared by the prepared cloud's index and the
 * evaluator's per-yaw views.
 */
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace grasp_adjust {

/**
 * @brief Cells numbered x fastest, then y, then z; the points of cell k occupy [start[k], start[k + 1]) of the order
 * build() returns, so the cells of one row (fixed y and z) are one contiguous range.
 */
struct CellGrid {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Array3i dims = Eigen::Array3i::Zero();
  float cell = 0.01f;
  float inv_cell = 100.0f;      ///< 1 / cell: build and lookups share this one mapping
  std::vector<uint32_t> start;  ///< one offset per cell plus one

  /**
   * @brief Builds the grid over @p n points (coordinate arrays @p x, @p y, @p z) with cells of @p cell_size, grown by
   * doubling until the grid has at most @p max_cells (and 2^30) cells. Fills @p order with the stable counting-sort
   * permutation: order[slot] is the input index of the point stored at slot.
   */
  void build(size_t n, const float* x, const float* y, const float* z, float cell_size, size_t max_cells,
             std::vector<uint32_t>& order);

  bool empty() const { return start.empty() || start.back() == 0; }
  /// Cell index along @p axis of coordinate @p v, clamped to the grid.
  int cellOf(float v, int axis) const {
    const float f = (v - origin[axis]) * inv_cell;
    int i = static_cast<int>(f);
    i -= static_cast<int>(f < static_cast<float>(i));  // floor without a library call
    return i < 0 ? 0 : (i >= dims[axis] ? dims[axis] - 1 : i);
  }
  /// Offset of the first point of cell (@p i, @p j, @p k).
  uint32_t offset(int i, int j, int k) const { return start[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i]; }
  /// Offset one past the last point of cell (@p i, @p j, @p k).
  uint32_t endOffset(int i, int j, int k) const {
    return start[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i + 1];
  }

 private:
  std::vector<uint32_t> cell_of_;  ///< scratch of build(): the cell of each input point
};

}  // namespace grasp_adjust
