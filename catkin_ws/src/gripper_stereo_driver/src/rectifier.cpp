#include "gripper_stereo_driver/rectifier.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace gripper_stereo_driver {

namespace {
template <size_t N>
bool allFinite(const std::array<double, N>& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

std::string CameraCalibration::validate() const {
  if (width <= 0 || height <= 0) return "image size is zero (no calibration)";
  if (!allFinite(K) || !allFinite(R) || !allFinite(P)) return "calibration contains NaN or infinite values";
  for (double d : D)
    if (!std::isfinite(d)) return "distortion coefficients contain NaN or infinite values";
  if (K[0] <= 0 || K[4] <= 0) return "camera is uncalibrated (K has zero focal length)";
  if (P[0] <= 0 || P[5] <= 0) return "camera is uncalibrated (P has zero focal length)";
  if (distortion_model != "plumb_bob" && distortion_model != "rational_polynomial" && distortion_model != "equidistant")
    return "unsupported distortion model '" + distortion_model + "'";
  if (distortion_model == "equidistant" && D.size() != 4) return "equidistant model needs 4 coefficients";
  if (distortion_model != "equidistant" && !D.empty() && D.size() != 4 && D.size() != 5 && D.size() != 8 &&
      D.size() != 12 && D.size() != 14)
    return "unexpected number of distortion coefficients (" + std::to_string(D.size()) + ")";
  return "";
}

bool CameraCalibration::operator==(const CameraCalibration& o) const {
  return width == o.width && height == o.height && distortion_model == o.distortion_model && D == o.D && K == o.K &&
         R == o.R && P == o.P;
}

StereoCalibration StereoCalibration::fromPair(const CameraCalibration& left, const CameraCalibration& right) {
  std::string error = left.validate();
  if (!error.empty()) throw std::invalid_argument("left camera: " + error);
  error = right.validate();
  if (!error.empty()) throw std::invalid_argument("right camera: " + error);
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("left and right calibrations are for different image sizes");
  StereoCalibration s;
  s.fx = left.P[0];
  s.fy = left.P[5];
  s.cx = left.P[2];
  s.cy = left.P[6];
  s.cx_right = right.P[2];
  // Right P[3] = -fx' * B (camera_calibration's convention): the baseline in the right camera's own focal units.
  s.baseline = -right.P[3] / right.P[0];
  if (!(s.baseline > 0))
    throw std::invalid_argument("right projection has no positive baseline (P[3] must be -fx * B < 0)");
  if (std::abs(right.P[0] - left.P[0]) > 1e-6 * left.P[0] || std::abs(right.P[6] - left.P[6]) > 1e-3)
    throw std::invalid_argument("left and right projections differ in focal length or row: not a rectified pair");
  return s;
}

bool Rectifier::setCalibration(const CameraCalibration& c, std::string& error) {
  if (ready() && c == calibration_) return true;  // maps are reused as long as the calibration is unchanged
  error = c.validate();
  if (!error.empty()) return false;
  // Already rectified images (e.g. recordings of rectified frames): the maps would be the identity, skip them as
  // image_geometry does.
  bool identity = c.R == std::array<double, 9>{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (double d : c.D) identity &= d == 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) identity &= c.P[i * 4 + j] == c.K[i * 3 + j];
  if (identity) {
    map1_.release();
    map2_.release();
    identity_ = true;
    calibration_ = c;
    ++map_builds_;
    return true;
  }
  const cv::Mat K(3, 3, CV_64F, const_cast<double*>(c.K.data()));
  const cv::Mat R(3, 3, CV_64F, const_cast<double*>(c.R.data()));
  const cv::Mat P(3, 4, CV_64F, const_cast<double*>(c.P.data()));
  const cv::Mat D = c.D.empty() ? cv::Mat::zeros(1, 5, CV_64F) : cv::Mat(c.D).reshape(1, 1);
  const cv::Size size(c.width, c.height);
  cv::Mat m1, m2;
  try {
    if (c.distortion_model == "equidistant") {
      cv::fisheye::initUndistortRectifyMap(K, D, R, P.colRange(0, 3), size, CV_16SC2, m1, m2);
    } else {
      cv::initUndistortRectifyMap(K, D, R, P.colRange(0, 3), size, CV_16SC2, m1, m2);
    }
  } catch (const cv::Exception& e) {
    error = std::string("cannot build rectification maps: ") + e.what();
    return false;
  }
  map1_ = m1;
  map2_ = m2;
  identity_ = false;
  calibration_ = c;
  ++map_builds_;
  return true;
}

void Rectifier::rectify(const cv::Mat& image, cv::Mat& out) const {
  if (!ready()) throw std::logic_error("Rectifier::rectify before a calibration was set");
  if (image.cols != calibration_.width || image.rows != calibration_.height)
    throw std::invalid_argument("image size differs from the calibration's");
  if (identity_) {
    image.copyTo(out);
  } else {
    cv::remap(image, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  }
}

RawEncoding parseEncoding(const std::string& e) {
  if (e == "mono8" || e == "8UC1") return RawEncoding::kMono8;
  if (e == "bgr8") return RawEncoding::kBgr8;
  if (e == "rgb8") return RawEncoding::kRgb8;
  if (e == "bayer_bggr8") return RawEncoding::kBayerBggr8;
  if (e == "bayer_rggb8") return RawEncoding::kBayerRggb8;
  if (e == "bayer_gbrg8") return RawEncoding::kBayerGbrg8;
  if (e == "bayer_grbg8") return RawEncoding::kBayerGrbg8;
  return RawEncoding::kUnsupported;
}

bool debayer(const cv::Mat& raw, RawEncoding encoding, cv::Mat& mono, cv::Mat* colour, std::string& error) {
  // OpenCV names a Bayer pattern by the second row's second and third pixels, so ROS's bggr is OpenCV's RG
  // (checked by the tests against a synthetic mosaic).
  int to_bgr = -1, to_grey = -1;
  const int channels = encoding == RawEncoding::kBgr8 || encoding == RawEncoding::kRgb8 ? 3 : 1;
  if (encoding != RawEncoding::kUnsupported && (raw.depth() != CV_8U || raw.channels() != channels)) {
    error = "image data does not match its encoding (expected " + std::to_string(channels) + " 8-bit channel(s))";
    return false;
  }
  switch (encoding) {
    case RawEncoding::kMono8:
      mono = raw;
      if (colour) cv::cvtColor(raw, *colour, cv::COLOR_GRAY2BGR);
      return true;
    case RawEncoding::kBgr8:
      cv::cvtColor(raw, mono, cv::COLOR_BGR2GRAY);
      if (colour) *colour = raw;
      return true;
    case RawEncoding::kRgb8:
      cv::cvtColor(raw, mono, cv::COLOR_RGB2GRAY);
      if (colour) cv::cvtColor(raw, *colour, cv::COLOR_RGB2BGR);
      return true;
    case RawEncoding::kBayerBggr8:
      to_bgr = cv::COLOR_BayerRG2BGR_EA;
      to_grey = cv::COLOR_BayerRG2GRAY;
      break;
    case RawEncoding::kBayerRggb8:
      to_bgr = cv::COLOR_BayerBG2BGR_EA;
      to_grey = cv::COLOR_BayerBG2GRAY;
      break;
    case RawEncoding::kBayerGbrg8:
      to_bgr = cv::COLOR_BayerGR2BGR_EA;
      to_grey = cv::COLOR_BayerGR2GRAY;
      break;
    case RawEncoding::kBayerGrbg8:
      to_bgr = cv::COLOR_BayerGB2BGR_EA;
      to_grey = cv::COLOR_BayerGB2GRAY;
      break;
    case RawEncoding::kUnsupported:
      error = "unsupported encoding";
      return false;
  }
  cv::cvtColor(raw, mono, to_grey);
  if (colour) cv::cvtColor(raw, *colour, to_bgr);
  return true;
}

}  // namespace gripper_stereo_driver
