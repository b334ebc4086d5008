#include "gripper_stereo_driver/disparity.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <random>

using namespace gripper_stereo_driver;

namespace {

/// A textured rectified pair: a background plane at disparity @p back and a square at @p front, plus sensor noise.
void makePair(cv::Size size, int back, int front, unsigned seed, cv::Mat& left, cv::Mat& right) {
  cv::RNG rng(seed);
  cv::Mat texture(size.height, size.width + 2 * front + 8, CV_8UC1);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  left = texture.colRange(front + 4, front + 4 + size.width).clone();
  right.create(size, CV_8UC1);
  const cv::Rect square(size.width / 2, size.height / 4, size.width / 4, size.height / 2);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      // Right pixel x shows the scene point that the left image has at x + d.
      const bool in_square = square.contains(cv::Point(x + front, y));
      const int d = in_square ? front : back;
      right.at<uint8_t>(y, x) = texture.at<uint8_t>(y, front + 4 + x + d);
    }
  cv::Mat noise(size, CV_16SC1);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2);
  cv::Mat r16;
  right.convertTo(r16, CV_16SC1);
  r16 += noise;
  r16.convertTo(right, CV_8UC1);
}

}  // namespace

TEST(Disparity, FastPathEqualsTheReferenceExactly) {
  if (!DisparityMatcher::cpuHasAvx2()) GTEST_SKIP() << "no AVX2: the fast path is off on this CPU";
  cv::Mat left, right;
  makePair(cv::Size(160, 100), 20, 37, 3, left, right);
  struct Case {
    int window, min_d, range, texture;
    double uniqueness;
    int speckle;
  };
  const Case cases[] = {{9, 8, 48, 10, 15, 0},  {5, 0, 64, 0, 0, 0},     {15, 16, 32, 10, 15, 50},
                        {21, 4, 48, 30, 25, 0}, {11, 12, 16, 10, 15, 0}, {7, 0, 112, 10, 10, 20}};
  for (const Case& c : cases) {
    DisparityParams p;
    p.correlation_window_size = c.window;
    p.min_disparity = c.min_d;
    p.disparity_range = c.range;
    p.texture_threshold = c.texture;
    p.uniqueness_ratio = c.uniqueness;
    p.speckle_size = c.speckle;
    DisparityMatcher matcher(p);
    ASSERT_TRUE(matcher.usesFastPath());
    cv::Mat fast, reference;
    matcher.compute(left, right, fast);
    referenceBlockMatching(left, right, p, reference);
    const int differing = cv::countNonZero(fast != reference);
    EXPECT_EQ(differing, 0) << "window " << c.window << " range [" << c.min_d << ", " << c.min_d + c.range << ")";
    EXPECT_GT(cv::countNonZero(fast != matcher.invalidValue()), 160 * 100 / 4) << "window " << c.window;
  }
}

TEST(Disparity, RowBandsGiveTheSerialResult) {
  if (!DisparityMatcher::cpuHasAvx2()) GTEST_SKIP() << "no AVX2: the fast path is off on this CPU";
  cv::Mat left, right;
  makePair(cv::Size(320, 240), 20, 37, 3, left, right);
  DisparityParams p;
  p.threads = 1;
  DisparityMatcher serial(p);
  cv::Mat expected;
  serial.compute(left, right, expected);
  ASSERT_GT(cv::countNonZero(expected != serial.invalidValue()), 320 * 240 / 4);
  const int previous = cv::getNumThreads();
  cv::setNumThreads(2);  // more bands than threads: a thread takes several
  for (int threads : {2, 3, 4, 64}) {  // 64: more than the rows allow (bands of at least 4 windows)
    p.threads = threads;
    DisparityMatcher banded(p);
    cv::Mat got;
    banded.compute(left, right, got);
    EXPECT_EQ(cv::countNonZero(got != expected), 0) << threads << " threads";
    banded.compute(left, right, got);  // the scratch kept from the first frame
    EXPECT_EQ(cv::countNonZero(got != expected), 0) << threads << " threads, second frame";
  }
  cv::setNumThreads(previous);
  p.threads = -1;
  EXPECT_FALSE(p.validate().empty());
}

TEST(Disparity, FastPathFindsTheTrueDisparityAndAgreesWithOpenCv) {
  cv::Mat left, right;
  makePair(cv::Size(640, 480), 40, 64, 7, left, right);
  DisparityParams p;  // near-field defaults: [16, 112)
  DisparityMatcher fast_matcher(p);
  p.fast_block_matching = false;
  DisparityMatcher opencv_matcher(p);
  EXPECT_FALSE(opencv_matcher.usesFastPath());
  cv::Mat fast, opencv;
  fast_matcher.compute(left, right, fast);
  opencv_matcher.compute(left, right, opencv);
  int valid = 0, correct = 0, both = 0, agree = 0;
  const cv::Rect square(320, 120, 160, 240);
  for (int y = 20; y < 460; ++y)
    for (int x = 140; x < 620; ++x) {
      const cv::Point p(x, y);
      // Skip the square's border band, where windows straddle two depths, and the background it hides from the
      // right camera (up to 64 px to its left).
      const cv::Rect inner(square.x + 10, square.y + 10, square.width - 20, square.height - 20);
      const cv::Rect outer(square.x - 74, square.y - 10, square.width + 84, square.height + 20);
      if (outer.contains(p) && !inner.contains(p)) continue;
      const double truth = inner.contains(p) ? 64 : 40;
      const short f = fast.at<short>(y, x), o = opencv.at<short>(y, x);
      if (f > fast_matcher.invalidValue()) {
        ++valid;
        if (std::abs(f / 16.0 - truth) <= 0.5) ++correct;
      }
      if (f > fast_matcher.invalidValue() && o > opencv_matcher.invalidValue()) {
        ++both;
        if (std::abs(f - o) <= 16) ++agree;
      }
    }
  ASSERT_GT(valid, 150000);
  EXPECT_GT(static_cast<double>(correct) / valid, 0.99);
  EXPECT_GT(static_cast<double>(agree) / both, 0.99);
}

TEST(Disparity, SemiGlobalMatchingRuns) {
  cv::Mat left, right, disparity;
  makePair(cv::Size(320, 240), 30, 50, 11, left, right);
  DisparityParams p;
  p.stereo_algorithm = DisparityParams::kSemiGlobal;
  p.correlation_window_size = 7;
  p.min_disparity = 0;
  p.disparity_range = 64;
  DisparityMatcher m(p);
  EXPECT_FALSE(m.usesFastPath());
  m.compute(left, right, disparity);
  ASSERT_EQ(disparity.type(), CV_16SC1);
  EXPECT_NEAR(disparity.at<short>(60, 150) / 16.0, 30, 1.0);
}

TEST(Disparity, BadParametersAndInputsAreRejected) {
  DisparityParams p;
  p.disparity_range = 50;
  EXPECT_FALSE(p.validate().empty());
  EXPECT_THROW(DisparityMatcher{p}, std::invalid_argument);
  p = DisparityParams();
  p.correlation_window_size = 8;
  EXPECT_THROW(DisparityMatcher{p}, std::invalid_argument);
  DisparityMatcher m;
  p.correlation_window_size = 4;
  EXPECT_THROW(m.setParams(p), std::invalid_argument);
  EXPECT_EQ(m.params().correlation_window_size, 15) << "a rejected update keeps the previous parameters";
  cv::Mat a(100, 100, CV_8UC1, cv::Scalar(0)), b(100, 90, CV_8UC1, cv::Scalar(0)), c(100, 100, CV_8UC3), out;
  EXPECT_THROW(m.compute(a, b, out), std::invalid_argument);
  EXPECT_THROW(m.compute(a, c, out), std::invalid_argument);
  EXPECT_THROW(m.compute(cv::Mat(), a, out), std::invalid_argument);
  // A featureless pair gives no disparity at all (texture test), not garbage.
  m.compute(a, a, out);
  EXPECT_EQ(cv::countNonZero(out != m.invalidValue()), 0);
}
