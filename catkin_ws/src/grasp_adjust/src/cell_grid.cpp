#include "grasp_adjust/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grasp_adjust {

void CellGrid::build(size_t n, const float* x, const float* y, const float* z, float cell_size, size_t max_cells,
                     std::vector<uint32_t>& order) {
  order.clear();
  if (n == 0) {
    dims.setZero();
    start.assign(1, 0);
    return;
  }
  float lo[3] = {x[0], y[0], z[0]}, hi[3] = {x[0], y[0], z[0]};
  for (size_t i = 0; i < n; ++i) {
    lo[0] = std::min(lo[0], x[i]);
    lo[1] = std::min(lo[1], y[i]);
    lo[2] = std::min(lo[2], z[i]);
    hi[0] = std::max(hi[0], x[i]);
    hi[1] = std::max(hi[1], y[i]);
    hi[2] = std::max(hi[2], z[i]);
  }
  cell = std::max(1e-3f, cell_size);
  for (;;) {
    for (int a = 0; a < 3; ++a) dims[a] = static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1;
    if (static_cast<double>(dims[0]) * dims[1] * dims[2] <= static_cast<double>(max_cells)) break;
    cell *= 2.0f;
  }
  origin = Eigen::Vector3f(lo[0], lo[1], lo[2]);
  inv_cell = 1.0f / cell;
  const size_t cells = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<uint32_t> cell_of(n);
  start.assign(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    // Every coordinate is >= origin here, so truncation is the floor of cellOf() (same cells, no floor correction).
    const int kx = std::min(dims[0] - 1, static_cast<int>((x[i] - lo[0]) * inv_cell));
    const int ky = std::min(dims[1] - 1, static_cast<int>((y[i] - lo[1]) * inv_cell));
    const int kz = std::min(dims[2] - 1, static_cast<int>((z[i] - lo[2]) * inv_cell));
    cell_of[i] = static_cast<uint32_t>((static_cast<size_t>(kz) * dims[1] + ky) * dims[0] + kx);
    ++start[cell_of[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  // Counting sort by cell, stable, so points keep their input order within a cell.
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  order.resize(n);
  for (size_t i = 0; i < n; ++i) order[next[cell_of[i]]++] = static_cast<uint32_t>(i);
}

}  // namespace grasp_adjust
