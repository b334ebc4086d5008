/**
 * @file disparity.h
 * @brief Disparity from a rectified pair: OpenCV's block matcher or SGBM, or our vectorised block matcher that gives
 * the same answer as OpenCV's (same pre-filter, cost, texture and uniqueness tests, sub-pixel fit) about 1.3x faster
 * on one core (bench/bench_chain.cpp).
 */
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace gripper_stereo_driver {

/**
 * @brief Matcher parameters, named and ranged as stereo_image_proc's Disparity.cfg so launch files and tuning habits
 * carry over. Defaults are for the gripper's near field: 0.086-0.60 m at f = 320 px and B = 0.03 m
 * (design notes section 5); the stock range [0, 64) sees nothing closer than 0.15 m there.
 */
struct DisparityParams {
  enum Algorithm { kBlockMatching = 0, kSemiGlobal = 1 };
  int stereo_algorithm = kBlockMatching;
  int prefilter_size = 9;            ///< px, normalisation window (OpenCV BM's normalised-response pre-filter only)
  int prefilter_cap = 31;            ///< bound of the x-Sobel pre-filter output, 1..63
  int correlation_window_size = 15;  ///< px, odd: SAD window edge
  int min_disparity = 16;            ///< px: 0.60 m at f * B = 9.6 px m
  int disparity_range = 96;          ///< px, multiple of 16: up to 111 px = 0.086 m
  double uniqueness_ratio = 10.0;    ///< %, the best cost must beat every non-neighbouring one by this margin
  int texture_threshold = 10;        ///< minimum window sum of |pre-filtered - cap| (too little texture: invalid)
  int speckle_size = 100;            ///< px, connected regions smaller than this are removed (0: off)
  int speckle_range = 4;             ///< 1/16 px, disparity step that separates speckle regions (as OpenCV BM)
  bool fullDP = false;               ///< SGBM: full 8-direction variant
  double P1 = 200.0;                 ///< SGBM smoothness penalty for +-1 px changes
  double P2 = 400.0;                 ///< SGBM smoothness penalty for larger changes
  int disp12MaxDiff = 0;             ///< SGBM left-right check tolerance (px, 0: off)
  /// Ours: for block matching use our AVX2 matcher when the CPU has AVX2 (OpenCV's otherwise).
  bool fast_block_matching = true;
  /// Ours: row bands the fast path matches in parallel (OpenCV's parallel_for_), the same result as one; 0: OpenCV's
  /// thread count (cv::getNumThreads, the machine's cores unless set). The matcher is most of the stereo chain's time
  /// and of the pipeline's frame-to-local-grasp latency (target 50 ms), and a second core is usually free then.
  int threads = 0;

  /// Empty if the parameters are usable, otherwise what is wrong.
  std::string validate() const;
};

/**
 * @brief Computes disparity images. Output: CV_16SC1 in 1/16 px (OpenCV's convention), invalid pixels set to
 * invalidValue() = (min_disparity - 1) * 16.
 */
class DisparityMatcher {
 public:
  /// @throws std::invalid_argument for invalid parameters (see DisparityParams::validate).
  explicit DisparityMatcher(const DisparityParams& params = DisparityParams());

  /// Replaces the parameters. @throws std::invalid_argument (the previous ones are kept).
  void setParams(const DisparityParams& params);
  const DisparityParams& params() const { return params_; }

  /// Left and right rectified mono8 images of one size; @p disparity receives CV_16SC1 of that size.
  /// @throws std::invalid_argument on empty, non-mono8 or mismatched inputs.
  void compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity);

  /// The value written for pixels without a disparity.
  short invalidValue() const { return static_cast<short>((params_.min_disparity - 1) * 16); }
  /// True if compute() runs our vectorised block matcher (else OpenCV's BM or SGBM).
  bool usesFastPath() const;
  /// True if this CPU can run the fast path.
  static bool cpuHasAvx2();

 private:
  void configureOpenCv();
  void computeFast(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity);

  DisparityParams params_;
  cv::Ptr<cv::StereoBM> bm_;
  cv::Ptr<cv::StereoSGBM> sgbm_;
  // Scratch of the fast path, kept between frames so a frame allocates nothing.
  cv::Mat left_filtered_, right_filtered_, right_flipped_, right_reversed_, texture_, texture_integral_;
  /// One row band's cost scratch (the fast path's threads).
  struct BandScratch {
    std::vector<unsigned short> column_costs;  ///< W x D
    std::vector<unsigned short> window_costs;  ///< W x D
  };
  std::vector<BandScratch> band_scratch_;
  cv::Mat speckle_buffer_;
};

/**
 * @brief Reference implementation of the fast matcher's rules, one pixel and one disparity at a time (tests only:
 * about 100x slower). Same output convention as DisparityMatcher::compute.
 */
void referenceBlockMatching(const cv::Mat& left, const cv::Mat& right, const DisparityParams& params,
                            cv::Mat& disparity);

/// OpenCV's x-Sobel pre-filter as StereoBM applies it: clip(Sobel_x, -cap, cap) + cap, border columns = cap.
void prefilterXSobel(const cv::Mat& src, int cap, cv::Mat& dst);

}  // namespace gripper_stereo_driver
