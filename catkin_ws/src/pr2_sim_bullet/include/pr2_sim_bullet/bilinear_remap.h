/**
 * @file bilinear_remap.h
 * @brief A fixed bilinear remap of an RGBA8 image to RGB8: how the renderer applies the lens distortion to each
 * frame's pinhole canvas.
 */
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace pr2_sim_bullet {

/**
 * @brief Where each output pixel reads its source, prepared once for a fixed map: the source's top-left texel and
 * the bilinear weights in fixed point (1/64 pixel across, 1/128 down).
 *
 * Ours rather than cv::remap because the map never changes and the output drops the alpha channel: one pass with
 * AVX2 (gathering each pixel's 2 x 2 texels, weighting them with two multiply-adds) takes a quarter of cv::remap's
 * time on the renderer's RGBA canvas, and its weights are finer than cv::remap's 1/32 pixel.
 */
class BilinearRemap {
 public:
  BilinearRemap() = default;
  /// @p map_x, @p map_y (CV_32FC1, the output's size): the source position of each output pixel, as for
  /// cv::remap. Positions are clamped to the source's area (@p source_size); a pixel there reads its edge.
  BilinearRemap(const cv::Mat& map_x, const cv::Mat& map_y, cv::Size source_size);

  /// Writes @p rgb (CV_8UC3, the maps' size) from @p rgba (CV_8UC4, continuous, of the source size given).
  void apply(const cv::Mat& rgba, cv::Mat& rgb) const;

  /// The same without AVX2, bit for bit (used where the CPU lacks it; public for the test that compares the two).
  void applyScalar(const cv::Mat& rgba, cv::Mat& rgb) const;

 private:
  cv::Size size_, source_size_;
  std::vector<int32_t> offset_;    ///< per output pixel: index of the top-left source texel
  std::vector<uint32_t> weights_;  ///< per output pixel: bytes wx0, wx1 (sum 64), wy0, wy1 (sum 128)
};

}  // namespace pr2_sim_bullet
