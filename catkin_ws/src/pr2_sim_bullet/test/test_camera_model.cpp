#include "pr2_sim_bullet/camera_model.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>

using pr2_sim_bullet::CameraModel;

TEST(CameraModel, Wge100Geometry) {
  const CameraModel m = CameraModel::wge100Gripper();
  EXPECT_EQ(m.width(), 640);
  EXPECT_EQ(m.height(), 480);
  EXPECT_NEAR(m.fx(), 320.0, 1e-9);  // 90 deg horizontal field of view
  const auto right = m.calibration(0.03);
  EXPECT_NEAR(right.P[3], -320.0 * 0.03, 1e-12);
  EXPECT_NEAR(-right.P[3] / right.P[0], 0.03, 1e-12);  // what stereo_image_proc reads as the baseline
  EXPECT_DOUBLE_EQ(m.calibration().P[3], 0.0);
}

TEST(CameraModel, DistortionRoundTrip) {
  const CameraModel m = CameraModel::wge100Gripper();
  for (double x = -0.9; x <= 0.9; x += 0.15) {
    for (double y = -0.7; y <= 0.7; y += 0.14) {
      const Eigen::Vector2d n(x, y);
      const Eigen::Vector2d back = m.undistort(m.distort(n));
      EXPECT_NEAR(back.x(), x, 1e-9);
      EXPECT_NEAR(back.y(), y, 1e-9);
    }
  }
}

TEST(CameraModel, AgreesWithOpenCvPlumbBob) {
  CameraModel m(640, 480, M_PI / 2, {-0.12, 0.015, 0.001, -0.0005, 0.0});
  const auto cal = m.calibration();
  const cv::Matx33d K(cal.K.data());
  const cv::Mat D(1, 5, CV_64F, const_cast<double*>(cal.D.data()));
  std::vector<cv::Point3d> object;
  for (double x = -0.8; x <= 0.8; x += 0.2) {
    for (double y = -0.6; y <= 0.6; y += 0.2) object.emplace_back(x, y, 1.0);
  }
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, projected);
  for (size_t i = 0; i < object.size(); ++i) {
    const Eigen::Vector2d ours = m.distort({object[i].x, object[i].y});
    EXPECT_NEAR(ours.x(), projected[i].x, 1e-6);
    EXPECT_NEAR(ours.y(), projected[i].y, 1e-6);
  }
  std::vector<cv::Point2d> undistorted;
  cv::undistortPoints(projected, undistorted, K, D, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (size_t i = 0; i < object.size(); ++i) {
    const Eigen::Vector2d ours = m.undistort({projected[i].x, projected[i].y});
    EXPECT_NEAR(ours.x(), undistorted[i].x, 1e-6);
    EXPECT_NEAR(ours.y(), undistorted[i].y, 1e-6);
  }
}

TEST(CameraModel, RejectsBadGeometry) {
  EXPECT_THROW(CameraModel(0, 480, 1.0, {}), std::invalid_argument);
  EXPECT_THROW(CameraModel(640, 480, 4.0, {}), std::invalid_argument);
}
