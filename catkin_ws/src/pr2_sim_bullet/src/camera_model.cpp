#include "pr2_sim_bullet/camera_model.h"

#include <cmath>
#include <stdexcept>

namespace pr2_sim_bullet {

CameraModel::CameraModel(int width, int height, double hfov_rad, const std::array<double, 5>& D)
    : width_(width), height_(height), D_(D) {
  if (width <= 0 || height <= 0 || !(hfov_rad > 0 && hfov_rad < M_PI)) {
    throw std::invalid_argument("camera needs a positive size and a field of view in (0, pi)");
  }
  fx_ = fy_ = 0.5 * width / std::tan(0.5 * hfov_rad);
  cx_ = 0.5 * (width - 1);
  cy_ = 0.5 * (height - 1);
}

CameraModel CameraModel::wge100Gripper() { return CameraModel(640, 480, M_PI / 2, {-0.12, 0.015, 0.0, 0.0, 0.0}); }

CameraModel CameraModel::headNarrow() { return CameraModel(640, 480, M_PI / 4, {-0.02, 0.0, 0.0, 0.0, 0.0}); }

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& n) const {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + D_[0] * r2 + D_[1] * r2 * r2 + D_[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * D_[2] * x * y + D_[3] * (r2 + 2 * x * x);
  const double yd = y * radial + D_[2] * (r2 + 2 * y * y) + 2 * D_[3] * x * y;
  return {fx_ * xd + cx_, fy_ * yd + cy_};
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& pixel) const {
  const double xd = (pixel.x() - cx_) / fx_, yd = (pixel.y() - cy_) / fy_;
  double x = xd, y = yd;
  for (int i = 0; i < 100; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1 + D_[0] * r2 + D_[1] * r2 * r2 + D_[4] * r2 * r2 * r2;
    const double dx = 2 * D_[2] * x * y + D_[3] * (r2 + 2 * x * x);
    const double dy = D_[2] * (r2 + 2 * y * y) + 2 * D_[3] * x * y;
    const double nx = (xd - dx) / radial, ny = (yd - dy) / radial;
    const double change = std::abs(nx - x) + std::abs(ny - y);
    x = nx;
    y = ny;
    if (change < 1e-12) break;
  }
  return {x, y};
}

Calibration CameraModel::calibration(double baseline) const {
  Calibration c;
  c.width = width_;
  c.height = height_;
  c.K = {fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1};
  c.D = D_;
  c.P = {fx_, 0, cx_, -fx_ * baseline, 0, fy_, cy_, 0, 0, 0, 1, 0};
  return c;
}

Eigen::Isometry3d opticalFrameLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

}  // namespace pr2_sim_bullet
