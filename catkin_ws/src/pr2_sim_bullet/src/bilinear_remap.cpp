#include "pr2_sim_bullet/bilinear_remap.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pr2_sim_bullet {

namespace {

constexpr int kShift = 13;  // 64 across times 128 down
constexpr int kRound = 1 << (kShift - 1);

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

inline uint8_t weighted(const uint8_t* top, const uint8_t* bottom, uint32_t w) {
  const int wx0 = w & 0xff, wx1 = (w >> 8) & 0xff, wy0 = (w >> 16) & 0xff, wy1 = w >> 24;
  const int value = (top[0] * wx0 + top[4] * wx1) * wy0 + (bottom[0] * wx0 + bottom[4] * wx1) * wy1;
  return static_cast<uint8_t>((value + kRound) >> kShift);
}

inline void scalarPixel(const uint8_t* src, int stride, int32_t offset, uint32_t w, uint8_t* out) {
  const uint8_t* top = src + 4 * static_cast<size_t>(offset);
  for (int c = 0; c < 3; ++c) out[c] = weighted(top + c, top + stride + c, w);
}

inline int64_t load64(const uint8_t* p) {
  int64_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

/// Four output pixels (i .. i + 3) as 16 int16 values, RGBA each, in lane order [i, i+1 | i+2, i+3].
__attribute__((target("avx2"))) inline __m256i fourPixels(const uint8_t* src, size_t stride, const int32_t* offset,
                                                          const uint32_t* weights) {
  const uint8_t* p0 = src + 4 * static_cast<size_t>(offset[0]);
  const uint8_t* p1 = src + 4 * static_cast<size_t>(offset[1]);
  const uint8_t* p2 = src + 4 * static_cast<size_t>(offset[2]);
  const uint8_t* p3 = src + 4 * static_cast<size_t>(offset[3]);
  // Each 64-bit lane: a pixel's two texels side by side (A RGBA, B RGBA), for the row above and the row below.
  const __m256i top = _mm256_set_epi64x(load64(p3), load64(p2), load64(p1), load64(p0));
  const __m256i bottom =
      _mm256_set_epi64x(load64(p3 + stride), load64(p2 + stride), load64(p1 + stride), load64(p0 + stride));
  // A0 B0 A1 B1 ...: each channel's pair next to each other for the multiply-add with (wx0, wx1).
  const __m256i pairs = _mm256_setr_epi8(0, 4, 1, 5, 2, 6, 3, 7, 8, 12, 9, 13, 10, 14, 11, 15, 0, 4, 1, 5, 2, 6, 3, 7,
                                         8, 12, 9, 13, 10, 14, 11, 15);
  const __m256i w = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(weights)));
  const __m256i wx = _mm256_shuffle_epi8(w, _mm256_setr_epi8(0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5, 8, 9, 8, 9,
                                                             8, 9, 8, 9, 12, 13, 12, 13, 12, 13, 12, 13));
  const __m256i h_top = _mm256_maddubs_epi16(_mm256_shuffle_epi8(top, pairs), wx);
  const __m256i h_bottom = _mm256_maddubs_epi16(_mm256_shuffle_epi8(bottom, pairs), wx);
  // (top, bottom) pairs per channel, then weighted by (wy0, wy1) as int16: pixels i and i+2 ...
  const char z = static_cast<char>(0x80);
  const __m256i wy_low = _mm256_shuffle_epi8(w, _mm256_setr_epi8(2, z, 3, z, 2, z, 3, z, 2, z, 3, z, 2, z, 3, z, 10, z,
                                                                 11, z, 10, z, 11, z, 10, z, 11, z, 10, z, 11, z));
  const __m256i wy_high = _mm256_shuffle_epi8(w, _mm256_setr_epi8(6, z, 7, z, 6, z, 7, z, 6, z, 7, z, 6, z, 7, z, 14, z,
                                                                  15, z, 14, z, 15, z, 14, z, 15, z, 14, z, 15, z));
  const __m256i round = _mm256_set1_epi32(kRound);
  const __m256i low = _mm256_srai_epi32(
      _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpacklo_epi16(h_top, h_bottom), wy_low), round), kShift);
  // ... and pixels i+1 and i+3.
  const __m256i high = _mm256_srai_epi32(
      _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpackhi_epi16(h_top, h_bottom), wy_high), round), kShift);
  return _mm256_packs_epi32(low, high);
}

__attribute__((target("avx2"))) void applyAvx2(const uint8_t* src, size_t stride, const int32_t* offset,
                                               const uint32_t* weights, size_t count, uint8_t* out, size_t& done) {
  // RGBA RGBA RGBA RGBA -> RGB x 4 in the low 12 bytes of each lane.
  const char z = static_cast<char>(0x80);
  const __m256i drop_alpha = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, z, z, z, z, 0, 1, 2, 4, 5, 6, 8,
                                              9, 10, 12, 13, 14, z, z, z, z);
  size_t i = 0;
  // Each group of 8 stores 28 bytes of which 24 are its own: stop while 2 pixels (6 bytes) remain after it.
  for (; i + 10 <= count; i += 8) {
    const __m256i a = fourPixels(src, stride, offset + i, weights + i);
    const __m256i b = fourPixels(src, stride, offset + i + 4, weights + i + 4);
    // 64-bit chunks come out as [0 1, 4 5, 2 3, 6 7]: put them in order.
    const __m256i bytes = _mm256_permute4x64_epi64(_mm256_packus_epi16(a, b), _MM_SHUFFLE(3, 1, 2, 0));
    const __m256i rgb = _mm256_shuffle_epi8(bytes, drop_alpha);
    uint8_t* o = out + 3 * i;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(o), _mm256_castsi256_si128(rgb));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(o + 12), _mm256_extracti128_si256(rgb, 1));
  }
  done = i;
}

}  // namespace

BilinearRemap::BilinearRemap(const cv::Mat& map_x, const cv::Mat& map_y, cv::Size source_size)
    : size_(map_x.size()), source_size_(source_size) {
  if (map_x.type() != CV_32FC1 || map_y.type() != CV_32FC1 || map_x.size() != map_y.size()) {
    throw std::invalid_argument("BilinearRemap: maps must be two CV_32FC1 of the same size");
  }
  if (source_size.width < 2 || source_size.height < 2) {
    throw std::invalid_argument("BilinearRemap: the source needs at least 2 x 2 pixels");
  }
  const size_t n = static_cast<size_t>(size_.area());
  offset_.resize(n);
  weights_.resize(n);
  for (int v = 0; v < size_.height; ++v) {
    for (int u = 0; u < size_.width; ++u) {
      const float x = std::clamp(map_x.at<float>(v, u), 0.f, static_cast<float>(source_size.width - 1));
      const float y = std::clamp(map_y.at<float>(v, u), 0.f, static_cast<float>(source_size.height - 1));
      // The top-left texel stays one inside the far edges, so its right and lower neighbours exist.
      const int x0 = std::min(static_cast<int>(x), source_size.width - 2);
      const int y0 = std::min(static_cast<int>(y), source_size.height - 2);
      const uint32_t wx1 = static_cast<uint32_t>(std::lround((x - x0) * 64));
      const uint32_t wy1 = static_cast<uint32_t>(std::lround((y - y0) * 128));
      const size_t k = static_cast<size_t>(v) * size_.width + u;
      offset_[k] = y0 * source_size.width + x0;
      weights_[k] = (64 - wx1) | (wx1 << 8) | ((128 - wy1) << 16) | (wy1 << 24);
    }
  }
}

void BilinearRemap::apply(const cv::Mat& rgba, cv::Mat& rgb) const {
  if (!cpuHasAvx2()) {
    applyScalar(rgba, rgb);
    return;
  }
  CV_Assert(rgba.type() == CV_8UC4 && rgba.size() == source_size_ && rgba.isContinuous());
  rgb.create(size_, CV_8UC3);
  CV_Assert(rgb.isContinuous());
  const size_t stride = 4 * static_cast<size_t>(source_size_.width);
  size_t done = 0;
  applyAvx2(rgba.data, stride, offset_.data(), weights_.data(), offset_.size(), rgb.data, done);
  for (size_t k = done; k < offset_.size(); ++k)
    scalarPixel(rgba.data, stride, offset_[k], weights_[k], rgb.data + 3 * k);
}

void BilinearRemap::applyScalar(const cv::Mat& rgba, cv::Mat& rgb) const {
  CV_Assert(rgba.type() == CV_8UC4 && rgba.size() == source_size_ && rgba.isContinuous());
  rgb.create(size_, CV_8UC3);
  CV_Assert(rgb.isContinuous());
  const int stride = 4 * source_size_.width;
  for (size_t k = 0; k < offset_.size(); ++k) scalarPixel(rgba.data, stride, offset_[k], weights_[k], rgb.data + 3 * k);
}

}  // namespace pr2_sim_bullet
