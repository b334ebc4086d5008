/**
 * @file renderer.h
 * @brief Headless OpenGL rendering (OSMesa on Mesa's llvmpipe) of the simulated cameras: textured colour images with
 * the projector's dot pattern, plumb_bob distortion, and exact depth.
 */
#pragma once

#include "pr2_sim_bullet/camera_model.h"
#include "pr2_sim_bullet/world.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pr2_sim_bullet {

/// The gripper's dot projector: a laser through a diffraction grating, seen as small bright dots on lit surfaces.
struct ProjectorSpec {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world_from_projector, optical axes (z forward)
  double hfov = 1.7;          ///< rad, horizontal spread of the pattern (a little wider than the cameras)
  double aspect = 4.0 / 3.0;  ///< width / height of the pattern
  double brightness = 90.0;   ///< grey levels a dot adds at 0.3 m; falls off with the square of the distance
  int dots = 30000;           ///< dots in the pattern
  uint32_t seed = 7;          ///< the pattern is fixed for a seed (a grating is a fixed pattern)
};

struct RenderParams {
  double near = 0.03;                                                ///< m, nearest depth drawn
  double far = 6.0;                                                  ///< m
  Eigen::Vector3d light_direction = Eigen::Vector3d(0.3, 0.2, 1.0);  ///< towards the light, world frame
  double ambient = 0.35;  ///< share of the light that reaches faces turned away
  /// Pixels of the pinhole canvas per image pixel at the image centre, in [0.5, 2]. Towards the edges the barrel
  /// distortion packs more of the canvas into each image pixel (with 0.9, 1.37 canvas pixels across at the WGE100's
  /// side edges, 1.42 x 1.29 at its corners). 0.9 draws 19 % fewer pixels than 1 (729 x 547 against 809 x 609 for
  /// the WGE100) for a slight softening of the image centre only: 1 does not give a sharp centre either, as there
  /// the pixels of an even-sized image fall half-way between canvas pixels and each is the mean of four.
  double canvas_scale = 0.9;
};

/// One camera image.
struct RenderOutput {
  cv::Mat colour;  ///< CV_8UC3, RGB, distorted like the camera
  cv::Mat depth;   ///< CV_32FC1, m along the optical axis (0 where nothing is seen), same pixels as colour; empty
                   ///< when the render was asked for no depth
};

/**
 * @brief Rasterises VisualParts with OpenGL 3.3 in an off-screen OSMesa context (no GPU, no display). A pinhole
 * image is drawn on a canvas large enough for the camera's distorted field, then remapped through the plumb_bob model
 * (maps built once per camera). Depth is written by the fragment shader as linear camera z in a float target, so it
 * is exact to float precision. The projector's line of sight is a shadow map: dots appear only where the projector
 * sees the surface.
 */
class Renderer {
 public:
  /// Throws std::runtime_error when no OpenGL 3.3 context can be created.
  explicit Renderer(const RenderParams& params = RenderParams());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the camera at @p world_from_optical (x right, y down, z forward). With @p projector the dot pattern
  /// is added where the projector lights the surface. Without @p with_depth the output's depth is left empty (it
  /// is not drawn, read back or remapped: a third of the work when only the image is wanted).
  RenderOutput render(const CameraModel& camera, const Eigen::Isometry3d& world_from_optical,
                      const std::vector<VisualPart>& parts, const ProjectorSpec* projector = nullptr,
                      bool with_depth = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Where each pixel of a camera's distorted image looks on the pinhole canvas the renderer draws for it: a focal
/// length in proportion to the camera's, the principal point at the canvas centre, the canvas just large enough for the
/// whole distorted field (plus a margin of two pixels), its rows bottom-up as OpenGL reads them back.
struct CanvasMaps {
  cv::Size canvas;
  cv::Mat map_x, map_y;  ///< CV_32FC1 of the camera's size: the canvas column and row each image pixel reads
};
/// @p scale: the canvas's focal length over the camera's (RenderParams::canvas_scale).
CanvasMaps canvasMaps(const CameraModel& camera, double scale);

/// Raw sensor output from a rendered colour image: what each pixel measures, either `bayer_bggr8` (one channel per
/// pixel, B G / G R) or `mono8` (grey), plus Gaussian noise of @p noise_sd grey levels, quantised to 8 bits.
/// Returns CV_8UC1.
cv::Mat toRawImage(const cv::Mat& rgb, bool bayer, double noise_sd, uint32_t seed);

}  // namespace pr2_sim_bullet
