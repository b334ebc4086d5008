/**
 * @file camera_model.h
 * @brief Pinhole camera with plumb_bob distortion, as ROS's camera_calibration writes it (K, D, R, P).
 */
#pragma once

#include <Eigen/Geometry>

#include <array>

namespace pr2_sim_bullet {

/// Calibration of one camera in ROS CameraInfo terms (row-major K 3x3, R 3x3, P 3x4; D = k1 k2 p1 p2 k3).
struct Calibration {
  int width = 0;
  int height = 0;
  std::array<double, 9> K{};
  std::array<double, 5> D{};
  std::array<double, 9> R{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::array<double, 12> P{};
};

/// A distorted pinhole camera.
class CameraModel {
 public:
  /// @param hfov_rad horizontal field of view of the undistorted pinhole; D the plumb_bob coefficients.
  CameraModel(int width, int height, double hfov_rad, const std::array<double, 5>& D);

  /// WGE100 gripper camera: 640 x 480, about 90 deg horizontal FOV, mild barrel distortion of a 2.5 mm lens.
  static CameraModel wge100Gripper();
  /// Head narrow stereo camera: 640 x 480, about 45 deg.
  static CameraModel headNarrow();

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  const std::array<double, 5>& distortion() const { return D_; }

  /// Normalised undistorted coordinates (x/z, y/z) to distorted pixel coordinates.
  Eigen::Vector2d distort(const Eigen::Vector2d& normalised) const;
  /// Distorted pixel to normalised undistorted coordinates (fixed-point iteration, converged to 1e-12).
  Eigen::Vector2d undistort(const Eigen::Vector2d& pixel) const;

  /// Calibration of this camera as the left (@p baseline = 0) or right camera of a rectified pair: the right
  /// camera's P carries Tx = -fx * baseline, so stereo_image_proc recovers the baseline.
  Calibration calibration(double baseline = 0.0) const;

 private:
  int width_, height_;
  double fx_, fy_, cx_, cy_;
  std::array<double, 5> D_;
};

/// Optical frame (z forward, x image right, y image down) at @p eye looking at @p target, image x horizontal.
Eigen::Isometry3d opticalFrameLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

}  // namespace pr2_sim_bullet
