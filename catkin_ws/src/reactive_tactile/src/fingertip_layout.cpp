#include "reactive_tactile/fingertip_layout.h"

namespace reactive_tactile {

const char* regionName(Region r) {
  switch (r) {
    case Region::kBack:
      return "back";
    case Region::kSide:
      return "side";
    case Region::kTip:
      return "tip";
    case Region::kPad:
      return "pad";
  }
  return "unknown";
}

namespace {
// Left fingertip frame: x along the finger towards the tip, the pad facing -y (towards the other finger).
Cell makeCell(int index, Region region, Eigen::Vector3f centre, Eigen::Vector3f normal, Eigen::Vector2f size,
              double cpn) {
  Cell c;
  c.index = index;
  c.region = region;
  c.centre = centre;
  c.normal = normal.normalized();
  c.size = size;
  c.counts_per_newton = cpn;
  return c;
}
}  // namespace

FingertipLayout::FingertipLayout(Finger finger) : finger_(finger) {
  const Eigen::Vector2f small(0.006f, 0.005f);
  cells_[0] = makeCell(0, Region::kBack, {0.0253f, -0.004f, 0.f}, {0, 1, 0}, {0.02f, 0.015f}, 600);
  cells_[1] = makeCell(1, Region::kSide, {0.0125f, -0.0098f, -0.0115f}, {0, 0, -1}, {0.015f, 0.01f}, 400);
  cells_[6] = makeCell(6, Region::kSide, {0.0125f, -0.0098f, 0.0115f}, {0, 0, 1}, {0.015f, 0.01f}, 400);
  cells_[2] = makeCell(2, Region::kTip, {0.0278f, -0.0103f, -0.0092f}, {1, 0, -1}, small, 600);
  cells_[3] = makeCell(3, Region::kTip, {0.0310f, -0.0103f, -0.0035f}, {1, 0, 0}, small, 600);
  cells_[4] = makeCell(4, Region::kTip, {0.0310f, -0.0103f, 0.0035f}, {1, 0, 0}, small, 600);
  cells_[5] = makeCell(5, Region::kTip, {0.0278f, -0.0103f, 0.0092f}, {1, 0, 1}, small, 600);
  const float row_x[kPadRows] = {0.0265f, 0.0205f, 0.0145f, 0.0085f, 0.0025f};
  const float col_z[kPadColumns] = {0.0056f, 0.0f, -0.0056f};
  for (int r = 0; r < kPadRows; ++r) {
    for (int c = 0; c < kPadColumns; ++c) {
      const int i = padCell(r, c);
      cells_[i] = makeCell(i, Region::kPad, {row_x[r], -0.015f, col_z[c]}, {0, -1, 0}, {0.006f, 0.0056f}, 1600);
      cells_[i].row = r;
      cells_[i].column = c;
    }
  }
  if (finger == Finger::kRight) {
    // The right fingertip is the left one mirrored in y and z (a rotation by pi about x).
    for (Cell& c : cells_) {
      c.centre.y() = -c.centre.y();
      c.centre.z() = -c.centre.z();
      c.normal.y() = -c.normal.y();
      c.normal.z() = -c.normal.z();
    }
  }
}

int FingertipLayout::cellAt(const Eigen::Vector3f& point, const Eigen::Vector3f& normal, float max_distance) const {
  const Eigen::Vector3f n = normal.normalized();
  if (!n.allFinite() || !point.allFinite()) return -1;
  int best = -1;
  float best_d2 = max_distance * max_distance;
  for (const Cell& c : cells_) {
    if (c.normal.dot(n) < 0.7071f) continue;
    const float d2 = (c.centre - point).squaredNorm();
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = c.index;
    }
  }
  return best;
}

const FingertipLayout& FingertipLayout::get(Finger finger) {
  static const FingertipLayout left(Finger::kLeft), right(Finger::kRight);
  return finger == Finger::kLeft ? left : right;
}

Eigen::Vector3f Cell::boxSize(float thickness) const {
  Eigen::Index thin = 0;
  normal.cwiseAbs().maxCoeff(&thin);
  Eigen::Vector3f out;
  for (int a = 0, k = 0; a < 3; ++a) out[a] = a == thin ? thickness : size[k++];
  return out;
}

}  // namespace reactive_tactile
