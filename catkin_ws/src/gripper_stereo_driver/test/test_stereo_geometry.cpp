#include "gripper_stereo_driver/stereo_geometry.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <random>

using namespace gripper_stereo_driver;

TEST(StereoGeometry, NearFieldArithmeticOfTheDesignNotes) {
  const StereoGeometry g(320.0, 0.03);
  EXPECT_NEAR(g.disparityAt(0.10), 96.0, 1e-9);
  EXPECT_NEAR(g.disparityAt(0.60), 16.0, 1e-9);
  EXPECT_NEAR(g.depthAt(96.0), 0.10, 1e-12);
  // The stock 64-disparity range sees no closer than 0.15 m.
  EXPECT_NEAR(g.depthAt(64.0), 0.15, 1e-12);
  const DisparityRange r = g.rangeFor(0.10, 0.60);
  EXPECT_EQ(r.num_disparities % 16, 0);
  EXPECT_LE(r.min_disparity, 16);
  EXPECT_GE(r.min_disparity + r.num_disparities - 1, 96);
  EXPECT_THROW(g.rangeFor(0.5, 0.1), std::invalid_argument);
  EXPECT_THROW(StereoGeometry(0.0, 0.03), std::invalid_argument);
}

TEST(StereoGeometry, ReprojectionOfKnownDisparityGivesKnownDepth) {
  const StereoGeometry g(320.0, 0.03);
  const cv::Point3d p = g.reproject(400.0, 100.0, 64.0, 319.5, 239.5);
  EXPECT_NEAR(p.z, 0.15, 1e-12);
  EXPECT_NEAR(p.x, (400.0 - 319.5) * 0.15 / 320.0, 1e-12);
  EXPECT_NEAR(p.y, (100.0 - 239.5) * 0.15 / 320.0, 1e-12);
  // Round trip: project the point back.
  EXPECT_NEAR(320.0 * p.x / p.z + 319.5, 400.0, 1e-9);
  EXPECT_NEAR(g.disparityAt(p.z), 64.0, 1e-9);
}

namespace {
/// A smooth scene (vertical shading plus a soft blob), optionally with a projector-like dot pattern on top.
cv::Mat frame(bool dots, unsigned seed) {
  cv::Mat img(240, 320, CV_8UC1);
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) img.at<uint8_t>(v, u) = static_cast<uint8_t>(60 + v / 3 + u / 8);
  }
  cv::GaussianBlur(img, img, cv::Size(9, 9), 3.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const double n = noise(rng);
      img.at<uint8_t>(v, u) = cv::saturate_cast<uint8_t>(img.at<uint8_t>(v, u) + n);
    }
  }
  if (dots) {
    for (int v = 3; v < img.rows; v += 7) {
      for (int u = 2 + (v / 7) % 3; u < img.cols; u += 6) cv::circle(img, {u, v}, 1, cv::Scalar(230), -1);
    }
  }
  return img;
}
}  // namespace

TEST(ProjectorClassifier, SeparatesTexturedFromPlainFrames) {
  ProjectorClassifier classifier;
  for (unsigned seed = 0; seed < 10; ++seed) {
    const double plain = textureEnergy(frame(false, seed));
    const double lit = textureEnergy(frame(true, seed));
    EXPECT_LT(plain, classifier.threshold()) << seed;
    EXPECT_GT(lit, 2 * classifier.threshold()) << seed;
    EXPECT_TRUE(classifier.classify(lit));
    EXPECT_FALSE(classifier.classify(plain));
  }
  // Hysteresis: a value just below the threshold keeps a lit state, just above keeps an unlit one.
  ProjectorClassifier h(10.0, 0.1);
  EXPECT_FALSE(h.classify(10.5));
  EXPECT_TRUE(h.classify(11.5));
  EXPECT_TRUE(h.classify(9.5));
  EXPECT_FALSE(h.classify(8.5));
  EXPECT_EQ(textureEnergy(cv::Mat()), 0.0);
}
