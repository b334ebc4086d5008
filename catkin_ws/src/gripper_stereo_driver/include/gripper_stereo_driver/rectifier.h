/**
 * @file rectifier.h
 * @brief Camera calibration (the fields of sensor_msgs/CameraInfo, without ROS), debayering, undistortion and
 * rectification with fixed-point maps built once per calibration, and reprojection of disparities to 3D.
 */
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace gripper_stereo_driver {

/// One camera's calibration, as camera_calibration writes it (CameraInfo's K, D, R, P, size, distortion model).
struct CameraCalibration {
  int width = 0, height = 0;
  std::string distortion_model = "plumb_bob";            ///< plumb_bob, rational_polynomial or equidistant
  std::vector<double> D;                                 ///< distortion coefficients
  std::array<double, 9> K{};                             ///< intrinsics of the raw image, row-major
  std::array<double, 9> R{{1, 0, 0, 0, 1, 0, 0, 0, 1}};  ///< rectifying rotation
  std::array<double, 12> P{};                            ///< projection of the rectified image, row-major

  /// Empty if usable, otherwise what is wrong (uncalibrated: zero K or P; bad size; unknown model; NaN).
  std::string validate() const;
  bool operator==(const CameraCalibration& o) const;
  bool operator!=(const CameraCalibration& o) const { return !(*this == o); }
};

/// Geometry of a rectified pair from the two projection matrices (right P[3] = -fx * baseline).
struct StereoCalibration {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< rectified left camera
  double cx_right = 0;                    ///< rectified right principal point (may differ from cx)
  double baseline = 0;                    ///< m

  /// @throws std::invalid_argument with the reason when the pair is not a rectified stereo pair.
  static StereoCalibration fromPair(const CameraCalibration& left, const CameraCalibration& right);
  /// Depth (m) of disparity @p d (px); <= 0 for disparities at or beyond infinity.
  double depth(double d) const { return fx * baseline / (d - (cx - cx_right)); }
};

/**
 * @brief Debayers and rectifies the images of one camera. The maps are built once per calibration (fixed-point
 * CV_16SC2 maps: about twice as fast to apply as float maps) and rebuilt only when the calibration changes.
 */
class Rectifier {
 public:
  /// Sets the calibration; returns false (keeping nothing) and sets @p error when it is unusable.
  bool setCalibration(const CameraCalibration& calibration, std::string& error);
  bool ready() const { return identity_ || !map1_.empty(); }
  /// True when the calibration maps every pixel to itself (no distortion, R = I, P = K): rectify() then copies.
  bool identity() const { return identity_; }
  const CameraCalibration& calibration() const { return calibration_; }
  /// Number of times the maps were (re)built (tests check that an unchanged calibration reuses them).
  int mapBuilds() const { return map_builds_; }

  /// Rectifies a mono8 or bgr8 image of the calibrated size into @p out (same type). Requires ready().
  void rectify(const cv::Mat& image, cv::Mat& out) const;

 private:
  CameraCalibration calibration_;
  cv::Mat map1_, map2_;
  bool identity_ = false;
  int map_builds_ = 0;
};

/// Encodings the chain reads (the names of sensor_msgs/image_encodings).
enum class RawEncoding { kMono8, kBgr8, kRgb8, kBayerBggr8, kBayerRggb8, kBayerGbrg8, kBayerGrbg8, kUnsupported };
RawEncoding parseEncoding(const std::string& encoding);

/**
 * @brief Converts a raw image to mono8 (@p mono) and, if @p colour is not null, to bgr8. Returns false with
 * @p error for unsupported encodings. Bayer images are demosaiced with OpenCV (edge-aware for colour).
 */
bool debayer(const cv::Mat& raw, RawEncoding encoding, cv::Mat& mono, cv::Mat* colour, std::string& error);

}  // namespace gripper_stereo_driver
