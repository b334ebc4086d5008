/**
 * @file stereo_geometry.h
 * @brief Near-field stereo arithmetic of the gripper camera and the projector's texture-energy classifier.
 */
#pragma once

#include <opencv2/core.hpp>

namespace gripper_stereo_driver {

/// Disparity search range for a block matcher (OpenCV conventions: num_disparities a multiple of 16).
struct DisparityRange {
  int min_disparity = 0;
  int num_disparities = 16;
};

/// Rectified stereo pair geometry: depth z = f * B / d.
class StereoGeometry {
 public:
  /// @param focal_px rectified focal length (px); @param baseline_m distance between the optical centres (m).
  StereoGeometry(double focal_px, double baseline_m);

  double focal() const { return focal_; }
  double baseline() const { return baseline_; }
  /// Disparity (px) of a point at depth @p z (m); 0 for non-positive depth.
  double disparityAt(double z) const;
  /// Depth (m) of disparity @p d (px); +inf for d <= 0.
  double depthAt(double d) const;
  /// Smallest matcher range covering depths [@p near_m, @p far_m]; throws std::invalid_argument if not 0 < near < far.
  DisparityRange rangeFor(double near_m, double far_m) const;
  /// The 3D point (left optical frame, m) of pixel (u, v) with disparity d, for principal point (cx, cy).
  cv::Point3d reproject(double u, double v, double d, double cx, double cy) const;

 private:
  double focal_;
  double baseline_;
};

/**
 * @brief Texture energy of a grey image: mean absolute Laplacian (a high-pass response), in grey levels.
 *
 * The projector's dots add strong high-frequency content, so lit frames score far above unlit ones of the same
 * scene; used to classify frames when no projector state stream exists (free-running projector on webcams).
 */
double textureEnergy(const cv::Mat& gray);

/// Classifies frames as lit / unlit from texture energy, with hysteresis so noise near the threshold cannot toggle.
class ProjectorClassifier {
 public:
  /// @param threshold energy above which a frame counts as lit; @param hysteresis band (fraction of threshold).
  explicit ProjectorClassifier(double threshold = 8.0, double hysteresis = 0.1);
  /// Returns true if the frame looks projector-lit.
  bool classify(double energy);
  double threshold() const { return threshold_; }

 private:
  double threshold_;
  double hysteresis_;
  bool last_ = false;
};

}  // namespace gripper_stereo_driver
