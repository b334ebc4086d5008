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
  // Eigen's reductions vectorise (a scalar std::min loop does not), which halves the build of a per-yaw view.
  const float* coords[3] = {x, y, z};
  float lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const Eigen::Map<const Eigen::ArrayXf> v(coords[a], static_cast<Eigen::Index>(n));
    lo[a] = v.minCoeff();
    hi[a] = v.maxCoeff();
  }
  max_cells = std::min(max_cells, size_t{1} << 30);
  cell = std::max(1e-3f, cell_size);
  for (;;) {
    for (int a = 0; a < 3; ++a) dims[a] = static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1;
    if (static_cast<double>(dims[0]) * dims[1] * dims[2] <= static_cast<double>(max_cells)) break;
    cell *= 2.0f;
  }
  origin = Eigen::Vector3f(lo[0], lo[1], lo[2]);
  inv_cell = 1.0f / cell;
  const size_t cells = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
  // order holds each point's cell until the scatter below needs it as output: cell_of_ keeps them instead, and is
  // kept between builds so that rebuilding a view allocates nothing.
  cell_of_.resize(n);
  // 32-bit cell arithmetic (at most 2^30 cells, above) so that GCC vectorises this loop (it was scalar: the per-yaw
  // views' builds went from 10 to 8.4 % of a global search).
  const int mx = dims[0] - 1, my = dims[1] - 1, mz = dims[2] - 1, sy = dims[0], sz = dims[0] * dims[1];
  const float ox = lo[0], oy = lo[1], oz = lo[2], inv = inv_cell;
  uint32_t* __restrict out = cell_of_.data();
  for (size_t i = 0; i < n; ++i) {
    // Every coordinate is >= origin here, so truncation is the floor of cellOf() (same cells, no floor correction).
    const int kx = std::min(mx, static_cast<int>((x[i] - ox) * inv));
    const int ky = std::min(my, static_cast<int>((y[i] - oy) * inv));
    const int kz = std::min(mz, static_cast<int>((z[i] - oz) * inv));
    out[i] = static_cast<uint32_t>(kz * sz + ky * sy + kx);
  }
  start.assign(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) ++start[cell_of_[i]];
  // Inclusive prefix sums make start[c] the end of cell c; the backward scatter then moves each start[c] down to
  // the beginning of its cell, and visiting points from the last keeps them in input order within a cell (stable).
  for (size_t c = 1; c < cells; ++c) start[c] += start[c - 1];
  start[cells] = static_cast<uint32_t>(n);
  order.resize(n);
  for (size_t i = n; i-- > 0;) order[--start[cell_of_[i]]] = static_cast<uint32_t>(i);
}

}  // namespace grasp_adjust
