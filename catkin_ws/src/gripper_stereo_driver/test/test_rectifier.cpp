#include "gripper_stereo_driver/cloud.h"
#include "gripper_stereo_driver/rectifier.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace gripper_stereo_driver;

namespace {

CameraCalibration fromMats(cv::Size size, const cv::Mat& K, const cv::Mat& D, const cv::Mat& R, const cv::Mat& P) {
  CameraCalibration c;
  c.width = size.width;
  c.height = size.height;
  c.D.assign(D.begin<double>(), D.end<double>());
  for (int i = 0; i < 9; ++i) c.K[i] = K.at<double>(i / 3, i % 3);
  for (int i = 0; i < 9; ++i) c.R[i] = R.at<double>(i / 3, i % 3);
  for (int i = 0; i < 12; ++i) c.P[i] = P.at<double>(i / 4, i % 4);
  return c;
}

/// Intensity-weighted centroid of the blob near @p guess (a 9 x 9 window).
cv::Point2d centroid(const cv::Mat& img, cv::Point2d guess) {
  double sum = 0, su = 0, sv = 0;
  for (int v = static_cast<int>(guess.y) - 4; v <= static_cast<int>(guess.y) + 4; ++v)
    for (int u = static_cast<int>(guess.x) - 4; u <= static_cast<int>(guess.x) + 4; ++u) {
      if (u < 0 || v < 0 || u >= img.cols || v >= img.rows) continue;
      const double w = img.at<uint8_t>(v, u);
      sum += w;
      su += w * u;
      sv += w * v;
    }
  return sum > 0 ? cv::Point2d(su / sum, sv / sum) : cv::Point2d(-1, -1);
}

}  // namespace

TEST(Rectifier, SyntheticDistortedPairComesOutRowAligned) {
  // Two wide-angle cameras 30 mm apart, slightly rotated against each other, with barrel distortion.
  const cv::Size size(640, 480);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 320, 0, 322, 0, 321, 238, 0, 0, 1);
  const cv::Mat K2 = (cv::Mat_<double>(3, 3) << 318, 0, 317, 0, 319, 243, 0, 0, 1);
  const cv::Mat D = (cv::Mat_<double>(1, 5) << -0.12, 0.015, 0.0005, -0.0003, 0);
  const cv::Mat D2 = (cv::Mat_<double>(1, 5) << -0.11, 0.013, -0.0004, 0.0002, 0);
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.01, -0.02, 0.008), R;
  cv::Rodrigues(rvec, R);
  const cv::Mat T = (cv::Mat_<double>(3, 1) << -0.03, 0.0006, 0.0004);  // right camera from left camera
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, D, K2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  const CameraCalibration left = fromMats(size, K, D, R1, P1), right = fromMats(size, K2, D2, R2, P2);

  // A grid of bright dots on points 0.15-0.4 m in front of the left camera, drawn into both raw images.
  std::vector<cv::Point3d> points;
  for (int i = -3; i <= 3; ++i)
    for (int j = -2; j <= 2; ++j) {
      const double z = 0.15 + 0.04 * (i + 3) + 0.01 * (j + 2);
      points.emplace_back(i * 0.12 * z, j * 0.12 * z, z);
    }
  std::vector<cv::Point2d> raw_l, raw_r;
  cv::projectPoints(points, cv::Mat::zeros(3, 1, CV_64F), cv::Mat::zeros(3, 1, CV_64F), K, D, raw_l);
  cv::projectPoints(points, rvec, T, K2, D2, raw_r);
  cv::Mat img_l(size, CV_8UC1, cv::Scalar(0)), img_r(size, CV_8UC1, cv::Scalar(0));
  for (size_t k = 0; k < points.size(); ++k) {
    // Sub-pixel centres: 4 fractional bits.
    cv::circle(img_l, cv::Point(cvRound(raw_l[k].x * 16), cvRound(raw_l[k].y * 16)), 40, cv::Scalar(255), -1,
               cv::LINE_AA, 4);
    cv::circle(img_r, cv::Point(cvRound(raw_r[k].x * 16), cvRound(raw_r[k].y * 16)), 40, cv::Scalar(255), -1,
               cv::LINE_AA, 4);
  }
  cv::GaussianBlur(img_l, img_l, cv::Size(5, 5), 1.0);
  cv::GaussianBlur(img_r, img_r, cv::Size(5, 5), 1.0);

  Rectifier rl, rr;
  std::string error;
  ASSERT_TRUE(rl.setCalibration(left, error)) << error;
  ASSERT_TRUE(rr.setCalibration(right, error)) << error;
  cv::Mat rect_l, rect_r;
  rl.rectify(img_l, rect_l);
  rr.rectify(img_r, rect_r);
  const StereoCalibration stereo = StereoCalibration::fromPair(left, right);
  EXPECT_NEAR(stereo.baseline, 0.03, 0.0005);

  std::vector<cv::Point2d> guess_l, guess_r;
  cv::undistortPoints(raw_l, guess_l, K, D, R1, P1);
  cv::undistortPoints(raw_r, guess_r, K2, D2, R2, P2);
  double worst = 0;
  int measured = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    const cv::Point2d a = centroid(rect_l, guess_l[k]), b = centroid(rect_r, guess_r[k]);
    if (a.x < 10 || b.x < 10 || a.x > 630 || b.x > 630 || a.y < 10 || b.y < 10 || a.y > 470 || b.y > 470) continue;
    ++measured;
    worst = std::max(worst, std::abs(a.y - b.y));
    // Depth from the rectified pair's disparity, along the rectified left camera's axis.
    const cv::Mat x = R1 * cv::Mat(points[k]);
    EXPECT_NEAR(stereo.depth(a.x - b.x), x.at<double>(2), 0.01 * x.at<double>(2)) << "dot " << k;
  }
  EXPECT_GT(measured, 25);
  EXPECT_LT(worst, 0.3) << "row residual between matching dots (px)";
}

TEST(Rectifier, MapsAreBuiltOncePerCalibrationAndBadCalibrationsRejected) {
  CameraCalibration c;
  c.width = 64;
  c.height = 48;
  c.K = {40, 0, 32, 0, 40, 24, 0, 0, 1};
  c.P = {40, 0, 32, 0, 0, 40, 24, 0, 0, 0, 1, 0};
  c.D = {0, 0, 0, 0, 0};
  Rectifier r;
  std::string error;
  // Already rectified: no maps, images copied unchanged.
  ASSERT_TRUE(r.setCalibration(c, error));
  EXPECT_TRUE(r.identity());
  cv::Mat in(48, 64, CV_8UC1), copy;
  cv::randu(in, 0, 255);
  r.rectify(in, copy);
  EXPECT_EQ(cv::countNonZero(in != copy), 0);
  c.D = {0.1, 0, 0, 0, 0};
  r = Rectifier();
  ASSERT_TRUE(r.setCalibration(c, error));
  ASSERT_TRUE(r.setCalibration(c, error));
  EXPECT_EQ(r.mapBuilds(), 1);
  c.D[0] = 0.05;
  ASSERT_TRUE(r.setCalibration(c, error));
  EXPECT_EQ(r.mapBuilds(), 2);

  CameraCalibration zero = c;
  zero.K = {};
  EXPECT_FALSE(r.setCalibration(zero, error));
  EXPECT_NE(error.find("uncalibrated"), std::string::npos) << error;
  EXPECT_EQ(r.calibration(), c) << "a rejected calibration keeps the previous maps";
  CameraCalibration nan = c;
  nan.P[0] = std::nan("");
  EXPECT_FALSE(r.setCalibration(nan, error));
  CameraCalibration model = c;
  model.distortion_model = "mystery";
  EXPECT_FALSE(r.setCalibration(model, error));
  cv::Mat out;
  EXPECT_THROW(r.rectify(cv::Mat(10, 10, CV_8UC1), out), std::invalid_argument) << "wrong image size";
}

TEST(Rectifier, BayerBggrDebayersToTheRightColours) {
  // B G / G R mosaic of a uniform colour (B 200, G 100, R 30).
  cv::Mat mosaic(16, 16, CV_8UC1);
  for (int v = 0; v < 16; ++v)
    for (int u = 0; u < 16; ++u)
      mosaic.at<uint8_t>(v, u) = v % 2 == 0 ? (u % 2 == 0 ? 200 : 100) : (u % 2 == 0 ? 100 : 30);
  cv::Mat mono, bgr;
  std::string error;
  ASSERT_TRUE(debayer(mosaic, parseEncoding("bayer_bggr8"), mono, &bgr, error)) << error;
  const cv::Vec3b c = bgr.at<cv::Vec3b>(8, 8);
  EXPECT_NEAR(c[0], 200, 2);
  EXPECT_NEAR(c[1], 100, 2);
  EXPECT_NEAR(c[2], 30, 2);
  EXPECT_NEAR(mono.at<uint8_t>(8, 8), 0.114 * 200 + 0.587 * 100 + 0.299 * 30, 3);
  EXPECT_FALSE(debayer(mosaic, parseEncoding("yuv422"), mono, nullptr, error));
  EXPECT_FALSE(debayer(cv::Mat(4, 4, CV_8UC3), parseEncoding("mono8"), mono, nullptr, error));
}

TEST(Cloud, KnownDisparityReprojectsToKnownDepth) {
  CameraCalibration l, r;
  l.width = r.width = 64;
  l.height = r.height = 48;
  l.K = r.K = {320, 0, 32, 0, 320, 24, 0, 0, 1};
  l.P = {320, 0, 32, 0, 0, 320, 24, 0, 0, 0, 1, 0};
  r.P = {320, 0, 32, -320 * 0.03, 0, 320, 24, 0, 0, 0, 1, 0};
  const StereoCalibration s = StereoCalibration::fromPair(l, r);
  cv::Mat fixed(48, 64, CV_16SC1, cv::Scalar(48 * 16)), d;
  fixed.at<short>(0, 0) = -16;  // invalid
  disparityToFloat(fixed, -16, d);
  std::vector<CloudPoint> cloud(64 * 48);
  const int valid = disparityToCloud(d, 16, s, cv::Mat(), CloudLimits(), cloud.data());
  EXPECT_EQ(valid, 64 * 48 - 1);
  EXPECT_TRUE(std::isnan(cloud[0].z));
  const CloudPoint& p = cloud[10 * 64 + 42];
  EXPECT_NEAR(p.z, 0.2, 1e-6);  // 320 px * 0.03 m / 48 px
  EXPECT_NEAR(p.x, (42 - 32) * 0.2 / 320, 1e-6);
  EXPECT_NEAR(p.y, (10 - 24) * 0.2 / 320, 1e-6);
  // Depth limits.
  CloudLimits near;
  near.max_depth = 0.1;
  EXPECT_EQ(disparityToCloud(d, 16, s, cv::Mat(), near, cloud.data()), 0);
  // A calibration that is not a stereo pair is refused.
  r.P[3] = 0;
  EXPECT_THROW(StereoCalibration::fromPair(l, r), std::invalid_argument);
}

TEST(Cloud, CropKeepsTheBoxAndTheVoxelFilterThinsIt) {
  std::vector<CloudPoint> cloud;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) cloud.push_back({i * 0.001f, j * 0.001f, 0.2f, 0});
  cloud.push_back({std::nanf(""), 0, 0, 0});
  CropBox box;
  box.min = Eigen::Vector3f(0, 0, 0.1f);
  box.max = Eigen::Vector3f(0.0495f, 0.0995f, 0.3f);
  box.voxel_size = 0;
  EXPECT_EQ(cropAndFilter(cloud.data(), cloud.size(), Eigen::Isometry3f::Identity(), box).size(), 50u * 100u);
  box.voxel_size = 0.01;
  const size_t thinned = cropAndFilter(cloud.data(), cloud.size(), Eigen::Isometry3f::Identity(), box).size();
  EXPECT_GE(thinned, 50u);
  EXPECT_LE(thinned, 72u);
  // The box is in its own frame: shifting the camera moves the points out of it.
  const Eigen::Isometry3f away(Eigen::Translation3f(1, 0, 0));
  EXPECT_TRUE(cropAndFilter(cloud.data(), cloud.size(), away, box).empty());
  box.max.x() = -1;
  EXPECT_FALSE(box.validate().empty());
}
