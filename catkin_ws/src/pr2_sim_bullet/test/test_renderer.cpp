#include "pr2_sim_bullet/bilinear_remap.h"
#include "pr2_sim_bullet/renderer.h"
#include "pr2_sim_bullet/stereo_rig.h"
#include "pr2_sim_bullet/urdf_loader.h"
#include "pr2_sim_bullet/world.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace pr2_sim_bullet;

namespace {

const char* kScene = R"(
table: {height: 0.75, centre: [0.5, 0.0], size: [1.2, 0.8]}
objects:
  - {name: box, shape: box, size: [0.06, 0.10, 0.08], mass: 0.3, pose: {xyz: [0.45, -0.05, 0.79], rpy: [0, 0, 0.4]}}
  - {name: can, shape: cylinder, size: {diameter: 0.065, height: 0.10}, mass: 0.3, pose: {xyz: [0.52, 0.08, 0.80]}}
  - {name: ball, shape: sphere, size: {diameter: 0.06}, mass: 0.1, pose: {xyz: [0.36, 0.07, 0.78]}}
)";

/// Whether (u, v) lies on or next to an edge, where a sample is ambiguous: the depth within two pixels is not a
/// plane (its second differences exceed @p step) or jumps.
bool nearEdge(const cv::Mat& depth, int u, int v, float step) {
  auto at = [&](int uu, int vv) { return depth.at<float>(vv, uu); };
  if (u < 3 || v < 3 || u >= depth.cols - 3 || v >= depth.rows - 3) return true;
  for (int k = 1; k <= 2; ++k) {
    for (int dv = -2; dv <= 2; ++dv) {
      for (int du = -2; du <= 2; ++du) {
        const int uu = u + du, vv = v + dv;
        if (at(uu, vv) <= 0) return true;
        if (std::abs(at(uu - 1, vv) + at(uu + 1, vv) - 2 * at(uu, vv)) > step) return true;
        if (std::abs(at(uu, vv - 1) + at(uu, vv + 1) - 2 * at(uu, vv)) > step) return true;
      }
    }
  }
  return false;
}

Eigen::Vector3d pixelRay(const CameraModel& camera, const Eigen::Isometry3d& optical, int u, int v) {
  const Eigen::Vector2d n = camera.undistort(Eigen::Vector2d(u, v));
  return optical.linear() * Eigen::Vector3d(n.x(), n.y(), 1.0);
}

/// Compares the rendered depth of every @p step-th pixel at 0.1-0.6 m away from edges with Bullet's ray cast through
/// it (within 0.5 mm), and calls @p f(depth, ray cast depth, hit point) for each.
template <typename F>
void expectDepthMatchesRayCasts(const World& world, const CameraModel& camera, const Eigen::Isometry3d& optical,
                                const cv::Mat& depth, int step, F f) {
  for (int v = 4; v < depth.rows - 4; v += step) {
    for (int u = 4; u < depth.cols - 4; u += step) {
      const float d = depth.at<float>(v, u);
      if (!(d >= 0.1f && d <= 0.6f) || nearEdge(depth, u, v, 0.0003f)) continue;
      Eigen::Vector3d hit;
      const Eigen::Vector3d dir = pixelRay(camera, optical, u, v);
      if (!world.rayCast(optical.translation(), optical.translation() + 2.0 * dir, hit)) {
        ADD_FAILURE() << "the ray of pixel " << u << ", " << v << " hits nothing";
        continue;
      }
      const double z = (optical.inverse() * hit).z();
      EXPECT_NEAR(z, d, 0.0005) << "pixel " << u << ", " << v;
      f(d, z, hit);
    }
  }
}

/// Whether the projector's rays to the surface points seen at (u, v) and 4 pixels around it are all blocked.
bool deepInShadow(const World& world, const CameraModel& camera, const Eigen::Isometry3d& optical, const cv::Mat& depth,
                  const Eigen::Vector3d& projector, int u, int v) {
  for (const auto& [du, dv] : {std::pair{0, 0}, {4, 0}, {-4, 0}, {0, 4}, {0, -4}, {4, 4}, {-4, -4}, {4, -4}, {-4, 4}}) {
    const int uu = u + du, vv = v + dv;
    if (uu < 0 || vv < 0 || uu >= depth.cols || vv >= depth.rows || !(depth.at<float>(vv, uu) > 0)) return false;
    const Eigen::Vector3d p =
        optical * (depth.at<float>(vv, uu) * pixelRay(camera, Eigen::Isometry3d::Identity(), uu, vv));
    Eigen::Vector3d hit;
    if (!world.rayCast(projector, projector + 1.2 * (p - projector), hit) || (hit - p).norm() < 0.01) return false;
  }
  return true;
}

}  // namespace

TEST(Renderer, DepthEqualsBulletRayCasts) {
  World world;
  world.load(parseScene(kScene, "render.yaml"));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  // From both sides, so every face direction of the objects is seen (back faces are culled: a wrongly wound face
  // would be missing from one of the views).
  double worst = 0;
  for (const Eigen::Isometry3d& optical : {opticalFrameLookingAt({0.22, 0.0, 0.98}, {0.47, 0.0, 0.77}),
                                           opticalFrameLookingAt({0.72, 0.05, 0.96}, {0.45, 0.0, 0.77})}) {
    const RenderOutput out = renderer.render(camera, optical, world.visuals());
    ASSERT_EQ(out.depth.cols, 640);
    ASSERT_EQ(out.depth.rows, 480);
    int compared = 0, near_range = 0;
    expectDepthMatchesRayCasts(world, camera, optical, out.depth, 6, [&](float d, double z, const Eigen::Vector3d&) {
      worst = std::max(worst, std::abs(z - d));
      ++compared;
      near_range += d < 0.3f;
    });
    EXPECT_GT(compared, 2000);
    EXPECT_GT(near_range, 100) << "the near field should be in the comparison";
  }
  RecordProperty("worst_depth_error_um", static_cast<int>(worst * 1e6));
}

TEST(Renderer, EveryPixelOfTheDistortedFieldIsDrawn) {
  // Looking down at the bare end of the table from 0.15 m: it fills the whole field, so every pixel, the corners and
  // edges of the distorted image included, must see it (the depth mask may hide only canvas pixels no pixel reads).
  World world;
  world.load(parseScene(kScene, "render.yaml"));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  const Eigen::Isometry3d optical = opticalFrameLookingAt({0.8, -0.15, 0.9}, {0.81, -0.15, 0.75});
  for (bool projector_on : {false, true}) {
    ProjectorSpec projector;
    projector.pose = optical;
    const RenderOutput out = renderer.render(camera, optical, world.visuals(), projector_on ? &projector : nullptr);
    cv::Mat grey;
    cv::cvtColor(out.colour, grey, cv::COLOR_RGB2GRAY);
    EXPECT_EQ(cv::countNonZero(out.depth > 0.14f), 640 * 480);
    EXPECT_EQ(cv::countNonZero(grey), 640 * 480);
    // Without depth wanted, the same image and no depth.
    const RenderOutput image_only =
        renderer.render(camera, optical, world.visuals(), projector_on ? &projector : nullptr, false);
    EXPECT_TRUE(image_only.depth.empty());
    EXPECT_EQ(cv::norm(image_only.colour, out.colour, cv::NORM_INF), 0);
  }
}

TEST(Renderer, MeshObjectsRenderAndCollideAsTheirHull) {
  World world;
  world.load(loadSceneFile(std::string(SCENES_DIR) + "/wedge_mesh.yaml"));
  // Settled on the table: the wedge's bottom face rests on it.
  EXPECT_NEAR(world.objectPose("wedge").translation().z(), 0.77, 0.002);
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  const Eigen::Isometry3d optical = opticalFrameLookingAt({0.35, -0.08, 0.95}, {0.55, -0.08, 0.77});
  const RenderOutput out = renderer.render(camera, optical, world.visuals());
  int on_wedge = 0;
  expectDepthMatchesRayCasts(world, camera, optical, out.depth, 4,
                             [&](float, double, const Eigen::Vector3d& hit) { on_wedge += hit.z() > 0.755; });
  EXPECT_GT(on_wedge, 200) << "the wedge should fill part of the view";
}

TEST(Renderer, ProjectorDotsOnlyWhereTheProjectorSeesTheSurface) {
  World world;
  // A tall box between the projector and the table casts a projector shadow that the camera (5 cm beside it) sees.
  world.load(parseScene(R"(
table: {height: 0.75, centre: [0.5, 0.0], size: [1.2, 0.8]}
objects:
  - {name: post, shape: box, size: [0.04, 0.04, 0.20], mass: 0.3, pose: {xyz: [0.40, 0.0, 0.85]}}
)",
                        "shadow.yaml"));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  const Eigen::Isometry3d optical = opticalFrameLookingAt({0.20, 0.0, 1.02}, {0.48, 0.0, 0.75});
  ProjectorSpec projector;
  projector.pose = opticalFrameLookingAt({0.20, 0.05, 1.02}, {0.48, 0.05, 0.75});
  const std::vector<VisualPart> parts = world.visuals();
  const RenderOutput off = renderer.render(camera, optical, parts);
  const RenderOutput on = renderer.render(camera, optical, parts, &projector);
  int lit = 0, lit_dots = 0, shadow = 0, shadow_dots = 0;
  for (int v = 3; v < 477; v += 2) {
    for (int u = 3; u < 637; u += 2) {
      const float d = on.depth.at<float>(v, u);
      if (!(d > 0.05f) || nearEdge(on.depth, u, v, 0.0003f)) continue;
      const Eigen::Vector3d p = optical * (d * pixelRay(camera, Eigen::Isometry3d::Identity(), u, v));
      // In the projector's field? (its optical z forward, about 1.7 rad wide, 4:3)
      const Eigen::Vector3d q = projector.pose.inverse() * p;
      if (q.z() <= 0 || std::abs(q.x() / q.z()) > 0.9 * std::tan(0.85) ||
          std::abs(q.y() / q.z()) > 0.9 * std::tan(0.85) * 0.75) {
        continue;
      }
      Eigen::Vector3d hit;
      const Eigen::Vector3d from = projector.pose.translation();
      const bool reaches = world.rayCast(from, from + 1.2 * (p - from), hit) && (hit - p).norm() < 0.004;
      const cv::Vec3b a = on.colour.at<cv::Vec3b>(v, u), b = off.colour.at<cv::Vec3b>(v, u);
      const int brighter = a[1] - b[1];
      if (reaches) {
        ++lit;
        lit_dots += brighter > 15;
      } else if (deepInShadow(world, camera, optical, on.depth, projector.pose.translation(), u, v)) {
        ++shadow;
        shadow_dots += brighter != 0;
      }
    }
  }
  EXPECT_GT(lit, 5000);
  EXPECT_GT(shadow, 300) << "the post's projector shadow should be in view";
  EXPECT_GT(static_cast<double>(lit_dots) / lit, 0.05) << "lit surfaces carry dots";
  EXPECT_EQ(shadow_dots, 0) << "no dots where the projector has no line of sight";
}

// The projector pass holds the pattern's values and is kept while nothing moves: a new pattern must redraw it.
TEST(Renderer, ANewPatternLightsTheSceneAlthoughNothingMoved) {
  World world;
  world.load(parseScene(kScene, "render.yaml"));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  const Eigen::Isometry3d optical = opticalFrameLookingAt({0.22, 0.0, 0.98}, {0.47, 0.0, 0.77});
  ProjectorSpec projector;
  projector.pose = opticalFrameLookingAt({0.22, 0.02, 0.98}, {0.47, 0.02, 0.77});
  const std::vector<VisualPart> parts = world.visuals();
  const cv::Mat first = renderer.render(camera, optical, parts, &projector).colour;
  projector.seed += 1;
  const cv::Mat other = renderer.render(camera, optical, parts, &projector).colour;
  projector.seed -= 1;
  const cv::Mat again = renderer.render(camera, optical, parts, &projector).colour;
  EXPECT_GT(cv::norm(first, other, cv::NORM_L1) / first.total(), 1.0) << "another pattern, other dots";
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0) << "the same pattern, the same image";
}

TEST(Renderer, TexturedSurfacesAndRawBayerImages) {
  World world;
  world.load(parseScene(kScene, "render.yaml"));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  const RenderOutput out =
      renderer.render(camera, opticalFrameLookingAt({0.22, 0.0, 0.98}, {0.47, 0.0, 0.77}), world.visuals());
  // The table's texture: a 20 x 20 patch of the image centre is not flat.
  cv::Mat grey;
  cv::cvtColor(out.colour, grey, cv::COLOR_RGB2GRAY);
  cv::Scalar mean, sd;
  cv::meanStdDev(grey(cv::Rect(310, 400, 20, 20)), mean, sd);
  EXPECT_GT(sd[0], 4.0);
  // Bayer BGGR of a pure red image: only the odd-row, odd-column sites carry it.
  const cv::Mat red(4, 4, CV_8UC3, cv::Scalar(200, 0, 0));  // RGB
  const cv::Mat raw = toRawImage(red, true, 0.0, 1);
  EXPECT_EQ(raw.at<uint8_t>(1, 1), 200);
  EXPECT_EQ(raw.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(raw.at<uint8_t>(0, 1), 0);
  const cv::Mat noisy = toRawImage(out.colour, false, 2.0, 3);
  EXPECT_EQ(noisy.type(), CV_8UC1);
  EXPECT_FALSE(cv::countNonZero(noisy != toRawImage(out.colour, false, 0.0, 3)) == 0) << "noise is added";
  EXPECT_EQ(cv::countNonZero(noisy != toRawImage(out.colour, false, 2.0, 3)), 0) << "seeded";
}

TEST(Renderer, RawImagesCarryEachSitesChannelAndTheSensorNoise) {
  // Odd width: the last column of a row is its even site's channel.
  cv::Mat rgb(4, 5, CV_8UC3);
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(10 * u + v, 100 + 10 * u + v, 200 + u + v);
  }
  const cv::Mat raw = toRawImage(rgb, true, 0.0, 1);
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) {
      const int channel = v % 2 == 0 ? (u % 2 == 0 ? 2 : 1) : (u % 2 == 0 ? 1 : 0);  // BGGR, RGB indices
      EXPECT_EQ(raw.at<uint8_t>(v, u), rgb.at<cv::Vec3b>(v, u)[channel]) << "site " << u << ", " << v;
    }
  }
  // The noise: zero mean, the requested standard deviation on every site, in both encodings.
  const cv::Mat flat(300, 300, CV_8UC3, cv::Scalar(100, 120, 140));
  for (bool bayer : {true, false}) {
    cv::Mat diff;
    cv::subtract(toRawImage(flat, bayer, 2.0, 5), toRawImage(flat, bayer, 0.0, 5), diff, cv::noArray(), CV_32F);
    cv::Scalar mean, sd;
    cv::meanStdDev(diff, mean, sd);
    EXPECT_NEAR(mean[0], 0.0, 0.05) << (bayer ? "bayer" : "mono");
    EXPECT_NEAR(sd[0], 2.0, 0.1) << (bayer ? "bayer" : "mono");
  }
}

TEST(StereoRig, AlternateModeLightsEveryOtherPairAndTheCamerasSeeTheFingertips) {
  World world;
  world.setGripper(loadGripperUrdf(std::string(URDF_DIR) + "/pr2_gripper.urdf"),
                   Eigen::Isometry3d(Eigen::Translation3d(0.20, 0.0, 0.86)));
  world.load(parseScene(kScene, "render.yaml"));
  Renderer renderer;
  StereoRig rig(renderer, CameraModel::wge100Gripper());
  rig.setMode(ProjectorMode::kAlternate);
  const StereoFrame a = rig.capture(world), b = rig.capture(world), c = rig.capture(world);
  EXPECT_TRUE(a.projector_on);
  EXPECT_FALSE(b.projector_on);
  EXPECT_TRUE(c.projector_on);
  EXPECT_EQ(b.sequence, a.sequence + 1);
  // Lit and plain exposures of the same scene differ only by the dots: the lit one is brighter, never darker.
  cv::Mat diff;
  cv::subtract(b.left.colour, a.left.colour, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  const cv::Mat changed = a.left.colour != b.left.colour;
  EXPECT_GT(cv::countNonZero(changed.reshape(1)), 1000);
  // The fingertips are in view of both cameras, about 16 cm away (beyond the camera's 10 cm minimum range).
  for (const RenderOutput* img : {&a.left, &a.right}) {
    const Eigen::Isometry3d optical = world.gripperFramePose(img == &a.left ? "r_gripper_stereo_left_optical_frame"
                                                                            : "r_gripper_stereo_right_optical_frame");
    // The middle of the left fingertip's top face (the camera looks down on it).
    const Eigen::Vector3d tip = optical.inverse() * world.fingertipPose(0) * Eigen::Vector3d(0.016, -0.0075, 0.0115);
    const Eigen::Vector2d px = rig.camera().distort(tip.head<2>() / tip.z());
    ASSERT_TRUE(px.x() >= 0 && px.x() < 640 && px.y() >= 0 && px.y() < 480);
    const float d = img->depth.at<float>(static_cast<int>(px.y()), static_cast<int>(px.x()));
    EXPECT_NEAR(d, tip.z(), 0.002) << "the left fingertip is what the camera sees there";
    EXPECT_GT(d, 0.09);
  }
  rig.setMode(ProjectorMode::kOff);
  EXPECT_FALSE(rig.capture(world).projector_on);
  rig.setMode(ProjectorMode::kOn);
  EXPECT_TRUE(rig.capture(world).projector_on);
  EXPECT_TRUE(rig.capture(world).projector_on);
}

TEST(BilinearRemap, MatchesExactBilinearInterpolationAndItsScalarPath) {
  // A random source and a smooth warp with every fractional position (scaled and shifted like the distortion maps),
  // on an output whose pixel count is no multiple of the SIMD group, with positions beyond the source clamped.
  cv::Mat rgba(61, 83, CV_8UC4);
  cv::RNG rng(5);
  rng.fill(rgba, cv::RNG::UNIFORM, 0, 256);
  const cv::Size out_size(77, 53);
  cv::Mat map_x(out_size, CV_32FC1), map_y(out_size, CV_32FC1);
  for (int v = 0; v < out_size.height; ++v) {
    for (int u = 0; u < out_size.width; ++u) {
      map_x.at<float>(v, u) = -1.5f + 1.1f * u + 0.003f * v * v;
      map_y.at<float>(v, u) = -0.7f + 1.2f * v + 0.002f * u * u;
    }
  }
  const BilinearRemap remap(map_x, map_y, rgba.size());
  cv::Mat fast, scalar;
  remap.apply(rgba, fast);
  remap.applyScalar(rgba, scalar);
  ASSERT_EQ(fast.type(), CV_8UC3);
  ASSERT_EQ(fast.size(), out_size);
  EXPECT_EQ(cv::norm(fast, scalar, cv::NORM_INF), 0) << "the AVX2 and the scalar paths differ";
  double sum = 0, worst = 0;
  for (int v = 0; v < out_size.height; ++v) {
    for (int u = 0; u < out_size.width; ++u) {
      const double x = std::clamp<double>(map_x.at<float>(v, u), 0, rgba.cols - 1);
      const double y = std::clamp<double>(map_y.at<float>(v, u), 0, rgba.rows - 1);
      const int x0 = std::min(static_cast<int>(x), rgba.cols - 2), y0 = std::min(static_cast<int>(y), rgba.rows - 2);
      const double ax = x - x0, ay = y - y0;
      for (int c = 0; c < 3; ++c) {
        auto at = [&](int yy, int xx) { return static_cast<double>(rgba.at<cv::Vec4b>(yy, xx)[c]); };
        const double exact = (at(y0, x0) * (1 - ax) + at(y0, x0 + 1) * ax) * (1 - ay) +
                             (at(y0 + 1, x0) * (1 - ax) + at(y0 + 1, x0 + 1) * ax) * ay;
        const double error = std::abs(fast.at<cv::Vec3b>(v, u)[c] - exact);
        sum += error;
        worst = std::max(worst, error);
      }
    }
  }
  // Weights in 1/64 and 1/128 steps on a random (worst-case sharp) image: within 3 grey levels, 0.6 on average.
  EXPECT_LE(worst, 3.0);
  EXPECT_LE(sum / (3.0 * out_size.area()), 0.6);
  EXPECT_THROW(BilinearRemap(map_x, cv::Mat(), rgba.size()), std::invalid_argument);
}

TEST(Renderer, RejectsBadParameters) {
  RenderParams params;
  params.canvas_scale = 0.3;
  EXPECT_THROW(Renderer{params}, std::invalid_argument);
  params = RenderParams();
  params.near = 0;
  EXPECT_THROW(Renderer{params}, std::invalid_argument);
  params = RenderParams();
  params.far = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Renderer{params}, std::invalid_argument);
}
