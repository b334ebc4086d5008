#include "gripper_stereo_driver/disparity.h"

#include <immintrin.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace gripper_stereo_driver {

namespace {

/// Largest window and cap for which a window cost (w * w * 2 * cap) fits the fast path's 16-bit lanes.
constexpr int kMaxFastWindow = 21;
constexpr int kMaxFastRange = 256;

/// The uniqueness ratio (%) as a 16-bit fixed-point factor: the per-pixel threshold then needs no float conversion.
inline int uniquenessFactor(double ratio) { return static_cast<int>(std::lround(ratio / 100.0 * 65536.0)); }

/// Uniqueness threshold: costs at or below it (other than the best and its neighbours) make a match ambiguous.
inline int uniquenessThreshold(int min_cost, int factor) {
  return min_cost + static_cast<int>((static_cast<int64_t>(min_cost) * factor) >> 16);
}

/// Fixed-point (1/16 px) disparity with OpenCV BM's sub-pixel fit (equiangular lines through best and neighbours).
/// The quotient in float: an integer division here cost a sixth of the matcher's time.
inline short subpixel(int d, int prev, int best, int next) {
  const int den = prev + next - 2 * best + std::abs(prev - next);
  const int offset = den != 0 ? static_cast<int>(static_cast<float>((prev - next) * 256) / static_cast<float>(den)) : 0;
  return static_cast<short>((d * 256 + offset + 15) >> 4);
}

}  // namespace

std::string DisparityParams::validate() const {
  if (stereo_algorithm != kBlockMatching && stereo_algorithm != kSemiGlobal)
    return "stereo_algorithm must be 0 (block matching) or 1 (SGBM)";
  if (prefilter_size < 5 || prefilter_size > 255 || prefilter_size % 2 == 0)
    return "prefilter_size must be odd and within 5..255";
  if (prefilter_cap < 1 || prefilter_cap > 63) return "prefilter_cap must be within 1..63";
  if (correlation_window_size < 5 || correlation_window_size > 255 || correlation_window_size % 2 == 0)
    return "correlation_window_size must be odd and within 5..255";
  if (min_disparity < -2048 || min_disparity > 2048) return "min_disparity must be within -2048..2048";
  if (disparity_range < 16 || disparity_range > 4096 || disparity_range % 16 != 0)
    return "disparity_range must be a positive multiple of 16 up to 4096";
  if (!(uniqueness_ratio >= 0 && uniqueness_ratio <= 100)) return "uniqueness_ratio must be within 0..100";
  if (texture_threshold < 0) return "texture_threshold must be >= 0";
  if (speckle_size < 0 || speckle_range < 0) return "speckle_size and speckle_range must be >= 0";
  if (!(P1 >= 0) || !(P2 >= P1)) return "SGBM needs 0 <= P1 <= P2";
  if (disp12MaxDiff < 0) return "disp12MaxDiff must be >= 0";
  if (threads < 0 || threads > 64) return "threads must be within 0..64 (0: OpenCV's thread count)";
  return "";
}

void prefilterXSobel(const cv::Mat& src, int cap, cv::Mat& dst) {
  CV_Assert(src.type() == CV_8UC1);
  dst.create(src.size(), CV_8UC1);
  const int w = src.cols, h = src.rows;
  for (int y = 0; y < h; ++y) {
    // Rows outside the image mirror the neighbouring one, as OpenCV's pre-filter does.
    const uint8_t* r1 = src.ptr<uint8_t>(y);
    const uint8_t* r0 = y > 0 ? src.ptr<uint8_t>(y - 1) : (h > 1 ? src.ptr<uint8_t>(y + 1) : r1);
    const uint8_t* r2 = y < h - 1 ? src.ptr<uint8_t>(y + 1) : (h > 1 ? src.ptr<uint8_t>(y - 1) : r1);
    uint8_t* out = dst.ptr<uint8_t>(y);
    out[0] = out[w - 1] = static_cast<uint8_t>(cap);
    for (int x = 1; x < w - 1; ++x) {
      int v = (r0[x + 1] - r0[x - 1]) + 2 * (r1[x + 1] - r1[x - 1]) + (r2[x + 1] - r2[x - 1]);
      v = std::min(std::max(v, -cap), cap) + cap;
      out[x] = static_cast<uint8_t>(v);
    }
  }
}

DisparityMatcher::DisparityMatcher(const DisparityParams& params) { setParams(params); }

void DisparityMatcher::setParams(const DisparityParams& params) {
  const std::string error = params.validate();
  if (!error.empty()) throw std::invalid_argument(error);
  params_ = params;
  configureOpenCv();
}

bool DisparityMatcher::cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

bool DisparityMatcher::usesFastPath() const {
  return params_.stereo_algorithm == DisparityParams::kBlockMatching && params_.fast_block_matching &&
         params_.min_disparity >= 0 && params_.correlation_window_size <= kMaxFastWindow &&
         params_.disparity_range <= kMaxFastRange && cpuHasAvx2();
}

void DisparityMatcher::configureOpenCv() {
  const DisparityParams& p = params_;
  if (p.stereo_algorithm == DisparityParams::kBlockMatching) {
    if (!bm_) bm_ = cv::StereoBM::create();
    bm_->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);  // what stereo_image_proc runs (the default)
    bm_->setPreFilterSize(p.prefilter_size);
    bm_->setPreFilterCap(p.prefilter_cap);
    bm_->setBlockSize(p.correlation_window_size);
    bm_->setMinDisparity(p.min_disparity);
    bm_->setNumDisparities(p.disparity_range);
    bm_->setUniquenessRatio(static_cast<int>(p.uniqueness_ratio));
    bm_->setTextureThreshold(p.texture_threshold);
    bm_->setSpeckleWindowSize(p.speckle_size);
    bm_->setSpeckleRange(p.speckle_range);
  } else {
    if (!sgbm_) sgbm_ = cv::StereoSGBM::create();
    sgbm_->setPreFilterCap(p.prefilter_cap);
    sgbm_->setBlockSize(p.correlation_window_size);
    sgbm_->setMinDisparity(p.min_disparity);
    sgbm_->setNumDisparities(p.disparity_range);
    sgbm_->setUniquenessRatio(static_cast<int>(p.uniqueness_ratio));
    sgbm_->setSpeckleWindowSize(p.speckle_size);
    sgbm_->setSpeckleRange(p.speckle_range);
    sgbm_->setP1(static_cast<int>(p.P1));
    sgbm_->setP2(static_cast<int>(p.P2));
    sgbm_->setDisp12MaxDiff(p.disp12MaxDiff > 0 ? p.disp12MaxDiff : -1);
    sgbm_->setMode(p.fullDP ? cv::StereoSGBM::MODE_HH : cv::StereoSGBM::MODE_SGBM);
  }
}

void DisparityMatcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity) {
  if (left.empty() || right.empty()) throw std::invalid_argument("empty image");
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1) throw std::invalid_argument("images must be mono8");
  if (left.size() != right.size()) throw std::invalid_argument("left and right images differ in size");
  if (usesFastPath()) {
    computeFast(left, right, disparity);
  } else if (params_.stereo_algorithm == DisparityParams::kBlockMatching) {
    bm_->compute(left, right, disparity);
  } else {
    sgbm_->compute(left, right, disparity);
  }
}

namespace {

struct FastFrame {
  const cv::Mat* left_filtered;   // H x W, pre-filtered left
  const cv::Mat* right_reversed;  // H x (W + pad), pre-filtered right with columns reversed, padded with cap
  const cv::Mat* texture;         // (H + 1) x (W + 1) CV_32S integral of |left_filtered - cap|
  unsigned short* column_costs;   // W x D
  unsigned short* window_costs;   // D scratch (one pixel's costs, for the sub-pixel fit)
  cv::Mat* disparity;             // H x W CV_16S, preset to invalid
  int row_begin, row_end;         // the output rows of this band, within [window / 2, H - window / 2)
  int min_disparity, range, window, texture_threshold;
  double uniqueness;
};

/// |a - p[0..15]| in 16-bit lanes, p read as 16 unsigned bytes.
__attribute__((target("avx2"))) inline __m256i absDiff(__m256i a, const uint8_t* p) {
  return _mm256_abs_epi16(
      _mm256_sub_epi16(a, _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)))));
}

/// The smallest of 16 unsigned 16-bit lanes.
__attribute__((target("avx2"))) inline int horizontalMin(__m256i v) {
  const __m128i half = _mm_min_epu16(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  return _mm_extract_epi16(_mm_minpos_epu16(half), 0);
}

/// The least of the 16 keys (high << 16 | low) built from the lanes of @p low and @p high.
__attribute__((target("avx2"))) inline unsigned horizontalMinKey(__m256i low, __m256i high) {
  __m256i keys = _mm256_min_epu32(_mm256_unpacklo_epi16(low, high), _mm256_unpackhi_epi16(low, high));
  __m128i k = _mm_min_epu32(_mm256_castsi256_si128(keys), _mm256_extracti128_si256(keys, 1));
  k = _mm_min_epu32(k, _mm_shuffle_epi32(k, _MM_SHUFFLE(1, 0, 3, 2)));
  k = _mm_min_epu32(k, _mm_shuffle_epi32(k, _MM_SHUFFLE(2, 3, 0, 1)));
  return static_cast<unsigned>(_mm_cvtsi128_si32(k));
}

/// @p costs with the lanes above @p last (lane index, may be negative or beyond 15) set to 0xFFFF: never the best,
/// never ambiguous. Lanes are disparities whose right window would leave the image.
__attribute__((target("avx2"))) inline __m256i excludeBeyond(__m256i costs, int last) {
  const __m256i lane = _mm256_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  return _mm256_or_si256(costs, _mm256_cmpgt_epi16(lane, _mm256_set1_epi16(static_cast<short>(std::min(last, 16)))));
}

/// Read at kNeighbourCentre - best + i, lane i is 0xFFFF exactly where |i - best| <= 1: the best disparity and its
/// neighbours, which the uniqueness test leaves out.
constexpr int kNeighbourCentre = kMaxFastRange;
const std::array<unsigned short, 2 * kMaxFastRange + 16> kNeighbourMask = [] {
  std::array<unsigned short, 2 * kMaxFastRange + 16> m{};
  for (int i = kNeighbourCentre - 1; i <= kNeighbourCentre + 1; ++i) m[i] = 0xFFFF;
  return m;
}();

/// Per-pixel decision flags: set by the best-disparity pass, kValid cleared by the uniqueness pass.
constexpr int32_t kValid = 1;  ///< the pixel gets a disparity
constexpr int32_t kFit = 2;    ///< both neighbours of the best are candidates: sub-pixel fit

/// Eight 32-bit lanes from @p a.
__attribute__((target("avx2"))) inline __m256i load8(const int32_t* a) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a));
}

/**
 * The last pass over a row: its disparities from the decisions, 8 pixels at a time. The same arithmetic as subpixel()
 * in float lanes (IEEE division and truncation are the same in a vector), so the values are bit for bit those of the
 * reference. Pixels without kValid keep what @p out holds.
 */
__attribute__((target("avx2"))) void subpixelRow(const int32_t* disp, const int32_t* prev, const int32_t* next,
                                                 const int32_t* lowest, const int32_t* flags, int begin, int end,
                                                 short* out) {
  int x = begin;
  const __m256i zero = _mm256_setzero_si256();
  for (; x + 8 <= end; x += 8) {
    const __m256i p = load8(prev + x), n = load8(next + x), b = load8(lowest + x), d = load8(disp + x),
                  fl = load8(flags + x);
    const __m256i den = _mm256_add_epi32(_mm256_sub_epi32(_mm256_add_epi32(p, n), _mm256_slli_epi32(b, 1)),
                                         _mm256_abs_epi32(_mm256_sub_epi32(p, n)));
    const __m256 quotient =
        _mm256_div_ps(_mm256_cvtepi32_ps(_mm256_slli_epi32(_mm256_sub_epi32(p, n), 8)), _mm256_cvtepi32_ps(den));
    // den == 0: offset 0 (the quotient there is not a number and is discarded).
    const __m256i offset = _mm256_andnot_si256(_mm256_cmpeq_epi32(den, zero), _mm256_cvttps_epi32(quotient));
    const __m256i fitted = _mm256_srai_epi32(
        _mm256_add_epi32(_mm256_add_epi32(_mm256_slli_epi32(d, 8), offset), _mm256_set1_epi32(15)), 4);
    const __m256i fit = _mm256_cmpeq_epi32(_mm256_and_si256(fl, _mm256_set1_epi32(kFit)), _mm256_set1_epi32(kFit));
    const __m256i value = _mm256_blendv_epi8(_mm256_slli_epi32(d, 4), fitted, fit);
    const __m256i valid =
        _mm256_cmpeq_epi32(_mm256_and_si256(fl, _mm256_set1_epi32(kValid)), _mm256_set1_epi32(kValid));
    const __m128i value16 = _mm_packs_epi32(_mm256_castsi256_si128(value), _mm256_extracti128_si256(value, 1));
    const __m128i valid16 = _mm_packs_epi32(_mm256_castsi256_si128(valid), _mm256_extracti128_si256(valid, 1));
    __m128i* o = reinterpret_cast<__m128i*>(out + x);
    _mm_storeu_si128(o, _mm_blendv_epi8(_mm_loadu_si128(o), value16, valid16));
  }
  for (; x < end; ++x) {
    if (!(flags[x] & kValid)) continue;
    out[x] = (flags[x] & kFit) ? subpixel(disp[x], prev[x], lowest[x], next[x]) : static_cast<short>(disp[x] * 16);
  }
}

/**
 * The vectorised matcher, NB = range / 16 blocks of 16 disparities in 256-bit registers.
 *
 * Why our own: OpenCV's StereoBM (4.6 in Debian) runs 128-bit SIMD and needs 22 ms per 640 x 480 frame for 96
 * disparities on one core of our machine; this one computes the same costs and applies the same tests in half of
 * that (8.8-9.5 vs 18.2 ms, bench/bench_chain.cpp, 2026-12-18). Costs are sums of absolute differences of the
 * pre-filtered images over the window, built incrementally: per row, every column's cost for every disparity is
 * updated by the row entering and the row leaving the window; per pixel the window cost is the running sum of
 * `window` column costs. Lanes hold disparities, so all arithmetic is on contiguous 16-bit vectors. The right image
 * is stored with its columns reversed so that R(x - d) for consecutive d is a contiguous, ascending load.
 */
template <int NB>
__attribute__((target("avx2"))) void fastRows(const FastFrame& f) {
  constexpr int D = NB * 16;
  const int W = f.left_filtered->cols;
  const int w = f.window, h = w / 2, md = f.min_disparity;
  unsigned short* cc = f.column_costs;
  // Lane k of block b holds disparity md + 16 b + k.
  const __m256i lane = _mm256_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const int uniqueness = uniquenessFactor(f.uniqueness);
  unsigned short* row = f.window_costs;  // W x D: one row of window costs
  const bool check_uniqueness = f.uniqueness > 0;
  // One row's decisions, for the passes after the first.
  std::vector<int32_t> disp(W), prev(W), next(W), lowest_cost(W), flags(W);

  auto rowL = [&](int y) { return f.left_filtered->ptr<uint8_t>(y); };
  auto rowR = [&](int y) { return f.right_reversed->ptr<uint8_t>(y); };

  // Column costs of the first output row's window, rows row_begin - h .. row_begin + h.
  std::fill(cc, cc + static_cast<size_t>(W) * D, 0);
  for (int y = f.row_begin - h; y <= f.row_begin + h; ++y) {
    const uint8_t* l = rowL(y);
    const uint8_t* r = rowR(y);
    for (int x = 0; x < W; ++x) {
      const __m256i lv = _mm256_set1_epi16(l[x]);
      const uint8_t* rp = r + (W - 1 - x + md);
      unsigned short* c = cc + static_cast<size_t>(x) * D;
      for (int b = 0; b < NB; ++b) {
        __m256i* cp = reinterpret_cast<__m256i*>(c + b * 16);
        _mm256_storeu_si256(cp, _mm256_add_epi16(_mm256_loadu_si256(cp), absDiff(lv, rp + b * 16)));
      }
    }
  }

  const int* tex_top = nullptr;
  const int* tex_bottom = nullptr;
  for (int y = f.row_begin; y < f.row_end; ++y) {
    const bool update = y > f.row_begin;  // the first output row uses the costs built above
    const uint8_t* l_in = update ? rowL(y + h) : nullptr;
    const uint8_t* l_out = update ? rowL(y - h - 1) : nullptr;
    const uint8_t* r_in = update ? rowR(y + h) : nullptr;
    const uint8_t* r_out = update ? rowR(y - h - 1) : nullptr;
    tex_top = f.texture->ptr<int>(y - h);
    tex_bottom = f.texture->ptr<int>(y + h + 1);
    short* out = f.disparity->ptr<short>(y);
    __m256i sum[NB];
    for (int b = 0; b < NB; ++b) sum[b] = _mm256_setzero_si256();

    for (int x = 0; x < W; ++x) {
      unsigned short* c = cc + static_cast<size_t>(x) * D;
      __m256i column[NB];  // this column's costs, kept in registers for the window sum
      if (update) {
        const __m256i lin = _mm256_set1_epi16(l_in[x]), lout = _mm256_set1_epi16(l_out[x]);
        const int j = W - 1 - x + md;
        for (int b = 0; b < NB; ++b) {
          __m256i* cp = reinterpret_cast<__m256i*>(c + b * 16);
          column[b] = _mm256_sub_epi16(_mm256_add_epi16(_mm256_loadu_si256(cp), absDiff(lin, r_in + j + b * 16)),
                                       absDiff(lout, r_out + j + b * 16));
          _mm256_storeu_si256(cp, column[b]);
        }
      } else {
        for (int b = 0; b < NB; ++b) column[b] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c + b * 16));
      }
      // Running window sum over columns x - w + 1 .. x (16-bit wrap-around is exact: the final sums fit).
      if (x >= w) {
        const unsigned short* c_old = cc + static_cast<size_t>(x - w) * D;
        for (int b = 0; b < NB; ++b)
          sum[b] = _mm256_sub_epi16(_mm256_add_epi16(sum[b], column[b]),
                                    _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c_old + b * 16)));
      } else {
        for (int b = 0; b < NB; ++b) sum[b] = _mm256_add_epi16(sum[b], column[b]);
      }
      // Pass 1 only stores each pixel's window costs; the passes below decide the pixels.
      if (x >= w - 1)
        for (int b = 0; b < NB; ++b)
          _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + static_cast<size_t>(x - h) * D + b * 16), sum[b]);
    }
    // Pass 2: each pixel's lowest cost and best disparity. Pass 3: the uniqueness test and the neighbours' costs.
    // Pass 4 (subpixelRow): the sub-pixel fits, 8 at a time. Split, each pass's per-pixel dependency chain is short
    // enough for the CPU to overlap several pixels (passes 2 and 3 merged again took about 4 % longer).
    for (int xo = h; xo < W - h; ++xo) {
      flags[xo] = 0;
      // Disparities whose right window leaves the image are not candidates: k <= kmax.
      const int kmax = std::min(D - 1, xo - h - md);
      if (kmax < 0) continue;
      const int texture = tex_bottom[xo + h + 1] - tex_top[xo + h + 1] - tex_bottom[xo - h] + tex_top[xo - h];
      if (texture < f.texture_threshold) continue;

      const unsigned short* costs = row + static_cast<size_t>(xo) * D;
      __m256i cost[NB];
      __m256i lowest = _mm256_set1_epi16(-1);
      for (int b = 0; b < NB; ++b) cost[b] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(costs + b * 16));
      if (kmax < D - 1)  // near the left border only
        for (int b = 0; b < NB; ++b) cost[b] = excludeBeyond(cost[b], kmax - 16 * b);
      for (int b = 0; b < NB; ++b) lowest = _mm256_min_epu16(lowest, cost[b]);
      // The smallest disparity holding the minimum, with no scan: per lane the first block holding that lane's
      // minimum (other lanes' indices masked to 0xFFFF), then the least (cost, index) pair over the 16 lanes as one
      // 32-bit key. All in vectors: where the best lies is unpredictable from pixel to pixel, and a movemask-and-scan
      // version made this the longest dependency chain of the matcher.
      const __m256i ones = _mm256_set1_epi16(-1);
      __m256i first = ones;
      for (int b = 0; b < NB; ++b) {
        const __m256i index = _mm256_add_epi16(lane, _mm256_set1_epi16(static_cast<short>(16 * b)));
        first = _mm256_min_epu16(first,
                                 _mm256_or_si256(index, _mm256_xor_si256(_mm256_cmpeq_epi16(cost[b], lowest), ones)));
      }
      const unsigned key = horizontalMinKey(first, lowest);
      const int min_cost = static_cast<int>(key >> 16);
      const int best = static_cast<int>(key & 0xFFFF);
      disp[xo] = best;
      lowest_cost[xo] = min_cost;
      // At a range cut short by the image border the true match may lie beyond it.
      flags[xo] = (kmax < D - 1 && best == kmax ? 0 : kValid) | (best > 0 && best < kmax ? kFit : 0);
    }
    for (int xo = h; xo < W - h; ++xo) {
      if (!(flags[xo] & kValid)) continue;
      const unsigned short* costs = row + static_cast<size_t>(xo) * D;
      const int best = disp[xo];
      if (check_uniqueness) {
        // Ambiguous if the lowest cost other than the best and its two neighbours is at or below the threshold:
        // those three lanes are masked to 0xFFFF by a window read from a table at the best's offset.
        const int kmax = std::min(D - 1, xo - h - md);
        const int thr = std::min(uniquenessThreshold(lowest_cost[xo], uniqueness), 0xFFFE);
        const unsigned short* window = kNeighbourMask.data() + kNeighbourCentre - best;
        __m256i cost[NB];
        for (int b = 0; b < NB; ++b)
          cost[b] = _mm256_or_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(costs + b * 16)),
                                    _mm256_loadu_si256(reinterpret_cast<const __m256i*>(window + 16 * b)));
        if (kmax < D - 1)
          for (int b = 0; b < NB; ++b) cost[b] = excludeBeyond(cost[b], kmax - 16 * b);
        __m256i others = _mm256_set1_epi16(-1);
        for (int b = 0; b < NB; ++b) others = _mm256_min_epu16(others, cost[b]);
        if (horizontalMin(others) <= thr) flags[xo] = 0;
      }
      // Neighbours inside the row (read also where the fit is not made: the values are then unused).
      prev[xo] = costs[std::max(best - 1, 0)];
      next[xo] = costs[std::min(best + 1, D - 1)];
      disp[xo] = md + best;
    }
    subpixelRow(disp.data(), prev.data(), next.data(), lowest_cost.data(), flags.data(), h, W - h, out);
  }
}

template <int NB>
void dispatch(int nb, const FastFrame& f) {
  if constexpr (NB <= kMaxFastRange / 16) {
    if (nb == NB) {
      fastRows<NB>(f);
    } else {
      dispatch<NB + 1>(nb, f);
    }
  } else {
    throw std::logic_error("disparity range outside the fast path");
  }
}

}  // namespace

void DisparityMatcher::computeFast(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity) {
  const DisparityParams& p = params_;
  const int W = left.cols, H = left.rows, D = p.disparity_range, cap = p.prefilter_cap;
  disparity.create(left.size(), CV_16SC1);
  disparity.setTo(cv::Scalar(invalidValue()));
  if (W < p.correlation_window_size || H < p.correlation_window_size) return;

  // Row bands, each with its own cost scratch, matched in parallel. Every band rebuilds its first window from the
  // images, so the result is bit for bit the serial one; the rebuild costs `window` rows per band, hence bands of at
  // least 4 windows.
  const int h = p.correlation_window_size / 2, rows = H - 2 * h;
  const int wanted = p.threads > 0 ? p.threads : std::max(1, cv::getNumThreads());
  const int bands = std::max(1, std::min(wanted, rows / (4 * p.correlation_window_size)));

  // The pre-filtered images (serial: running the two images in parallel gained nothing measurable), into buffers kept
  // between frames.
  prefilterXSobel(left, cap, left_filtered_);
  cv::absdiff(left_filtered_, cv::Scalar(cap), texture_);
  cv::integral(texture_, texture_integral_, CV_32S);
  prefilterXSobel(right, cap, right_filtered_);
  cv::flip(right_filtered_, right_flipped_, 1);
  cv::copyMakeBorder(right_flipped_, right_reversed_, 0, 0, 0, p.min_disparity + D + 16, cv::BORDER_CONSTANT,
                     cv::Scalar(cap));
  if (band_scratch_.size() < static_cast<size_t>(bands)) band_scratch_.resize(bands);
  for (int b = 0; b < bands; ++b) {
    band_scratch_[b].column_costs.resize(static_cast<size_t>(W) * D);
    band_scratch_[b].window_costs.resize(static_cast<size_t>(W) * D);
  }
  auto band = [&](int b) {
    FastFrame f;
    f.left_filtered = &left_filtered_;
    f.right_reversed = &right_reversed_;
    f.texture = &texture_integral_;
    f.column_costs = band_scratch_[b].column_costs.data();
    f.window_costs = band_scratch_[b].window_costs.data();
    f.disparity = &disparity;
    f.row_begin = h + static_cast<int>(static_cast<long>(rows) * b / bands);
    f.row_end = h + static_cast<int>(static_cast<long>(rows) * (b + 1) / bands);
    f.min_disparity = p.min_disparity;
    f.range = D;
    f.window = p.correlation_window_size;
    f.texture_threshold = p.texture_threshold;
    f.uniqueness = p.uniqueness_ratio;
    dispatch<1>(D / 16, f);
  };
  if (bands == 1) {
    band(0);
  } else {
    cv::parallel_for_(
        cv::Range(0, bands),
        [&](const cv::Range& r) {
          for (int b = r.start; b < r.end; ++b) band(b);
        },
        bands);
  }

  if (p.speckle_size > 0)
    cv::filterSpeckles(disparity, invalidValue(), p.speckle_size, p.speckle_range, speckle_buffer_);
}

void referenceBlockMatching(const cv::Mat& left, const cv::Mat& right, const DisparityParams& p, cv::Mat& disparity) {
  const int W = left.cols, H = left.rows, D = p.disparity_range, md = p.min_disparity, cap = p.prefilter_cap;
  const int h = p.correlation_window_size / 2;
  const short invalid = static_cast<short>((md - 1) * 16);
  disparity.create(left.size(), CV_16SC1);
  disparity.setTo(cv::Scalar(invalid));
  cv::Mat pl, pr;
  prefilterXSobel(left, cap, pl);
  prefilterXSobel(right, cap, pr);
  std::vector<int> cost(D);
  for (int y = h; y < H - h; ++y) {
    for (int x = h; x < W - h; ++x) {
      const int kmax = std::min(D - 1, x - h - md);
      if (kmax < 0) continue;
      int texture = 0;
      for (int j = -h; j <= h; ++j)
        for (int i = -h; i <= h; ++i) texture += std::abs(pl.at<uint8_t>(y + j, x + i) - cap);
      if (texture < p.texture_threshold) continue;
      int best = 0;
      for (int k = 0; k <= kmax; ++k) {
        int c = 0;
        for (int j = -h; j <= h; ++j)
          for (int i = -h; i <= h; ++i)
            c += std::abs(pl.at<uint8_t>(y + j, x + i) - pr.at<uint8_t>(y + j, x + i - md - k));
        cost[k] = c;
        if (c < cost[best]) best = k;  // the smallest disparity wins ties
      }
      if (kmax < D - 1 && best == kmax) continue;
      if (p.uniqueness_ratio > 0) {
        const int thr = std::min(uniquenessThreshold(cost[best], uniquenessFactor(p.uniqueness_ratio)), 0xFFFE);
        bool ambiguous = false;
        for (int k = 0; k <= kmax; ++k) ambiguous |= std::abs(k - best) > 1 && cost[k] <= thr;
        if (ambiguous) continue;
      }
      disparity.at<short>(y, x) = best > 0 && best < kmax
                                      ? subpixel(md + best, cost[best - 1], cost[best], cost[best + 1])
                                      : static_cast<short>((md + best) * 16);
    }
  }
  if (p.speckle_size > 0) cv::filterSpeckles(disparity, invalid, p.speckle_size, p.speckle_range);
}

}  // namespace gripper_stereo_driver
