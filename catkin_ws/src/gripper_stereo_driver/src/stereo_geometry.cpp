#include "gripper_stereo_driver/stereo_geometry.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gripper_stereo_driver {

StereoGeometry::StereoGeometry(double focal_px, double baseline_m) : focal_(focal_px), baseline_(baseline_m) {
  if (!(focal_px > 0) || !(baseline_m > 0)) throw std::invalid_argument("focal length and baseline must be positive");
}

double StereoGeometry::disparityAt(double z) const { return z > 0 ? focal_ * baseline_ / z : 0.0; }

double StereoGeometry::depthAt(double d) const {
  return d > 0 ? focal_ * baseline_ / d : std::numeric_limits<double>::infinity();
}

DisparityRange StereoGeometry::rangeFor(double near_m, double far_m) const {
  if (!(near_m > 0) || !(far_m > near_m)) throw std::invalid_argument("need 0 < near < far");
  DisparityRange r;
  r.min_disparity = static_cast<int>(std::floor(disparityAt(far_m)));
  const int max_d = static_cast<int>(std::ceil(disparityAt(near_m)));
  const int span = max_d - r.min_disparity + 1;
  r.num_disparities = (span + 15) / 16 * 16;
  return r;
}

cv::Point3d StereoGeometry::reproject(double u, double v, double d, double cx, double cy) const {
  const double z = depthAt(d);
  return {(u - cx) * z / focal_, (v - cy) * z / focal_, z};
}

double textureEnergy(const cv::Mat& gray) {
  if (gray.empty()) return 0.0;
  cv::Mat g = gray;
  if (g.channels() != 1) cv::cvtColor(gray, g, cv::COLOR_BGR2GRAY);
  cv::Mat lap;
  cv::Laplacian(g, lap, CV_32F, 1);
  return cv::mean(cv::abs(lap))[0];
}

ProjectorClassifier::ProjectorClassifier(double threshold, double hysteresis)
    : threshold_(threshold), hysteresis_(hysteresis) {}

bool ProjectorClassifier::classify(double energy) {
  const double band = threshold_ * hysteresis_;
  if (last_) {
    last_ = energy > threshold_ - band;
  } else {
    last_ = energy > threshold_ + band;
  }
  return last_;
}

}  // namespace gripper_stereo_driver
