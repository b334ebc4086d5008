// Generates the synthetic rectified stereo recording in this directory; see README.md for the scene and how to build.
//
// Usage: make_replay_data <output-dir>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

// Camera and scene; every number is in README.md.
constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kFocal = 320.0;  // px, both cameras, rectified
constexpr double kCx = 319.5;
constexpr double kCy = 239.5;
constexpr double kBaseline = 0.03;                         // m
constexpr double kPlaneDepth = 0.20;                       // m: background plane
constexpr double kBoxDepth = 0.12;                         // m: front face of a box in the middle
constexpr int kBoxU0 = 260, kBoxV0 = 180, kBoxSize = 120;  // box face in the left image (px)
constexpr int kFrames = 5;
constexpr int kSlidePx = 3;  // the texture slides this far per frame, so frames differ

// Speckle texture: random grey levels on a coarse grid, blurred to ~3 px features and quantised to 8 levels.
// Block matchers need texture in every window; quantising keeps the PNGs small.
cv::Mat speckle(cv::Size size, int mean, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(size.height / 2 + 1, size.width / 2 + 1, CV_8UC1);
  rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
  cv::Mat fine;
  cv::resize(coarse, fine, cv::Size(coarse.cols * 2, coarse.rows * 2), 0, 0, cv::INTER_NEAREST);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 1.0);
  fine = fine(cv::Rect(0, 0, size.width, size.height)).clone();
  // Stretch the blurred noise back to full contrast around the mean, then quantise.
  cv::Scalar m, sd;
  cv::meanStdDev(fine, m, sd);
  cv::Mat out;
  fine.convertTo(out, CV_8UC1, 50.0 / sd[0], mean - 50.0 * m[0] / sd[0]);
  // A lookup table, not (out / 32) * 32: OpenCV's matrix expressions would fold the two scalings into a no-op.
  cv::Mat lut(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) lut.at<uint8_t>(i) = static_cast<uint8_t>(i / 32 * 32 + 16);
  cv::LUT(out, lut, out);
  return out;
}

void writeCalibration(const std::string& path, const std::string& name, double tx) {
  std::ofstream f(path);
  f << "image_width: " << kWidth << "\nimage_height: " << kHeight << "\ncamera_name: " << name
    << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [" << kFocal << ", 0, " << kCx << ", 0, " << kFocal << ", "
    << kCy << ", 0, 0, 1]\n"
    << "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n"
    << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
    << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [" << kFocal << ", 0, " << kCx << ", " << tx << ", 0, "
    << kFocal << ", " << kCy << ", 0, 0, 0, 1, 0]\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output-dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  // Disparity d = f B / z of each surface; exact integers here (48 and 80 px), so the images need no resampling.
  const int plane_d = static_cast<int>(kFocal * kBaseline / kPlaneDepth + 0.5);
  const int box_d = static_cast<int>(kFocal * kBaseline / kBoxDepth + 0.5);
  // Textures are indexed by left-image column; the right camera sees column u of a surface with disparity d at
  // u - d, i.e. right(u) = texture(u + d).
  const int slide = kSlidePx * (kFrames - 1);
  const cv::Mat plane = speckle(cv::Size(kWidth + plane_d + slide, kHeight), 110, 1);
  const cv::Mat box = speckle(cv::Size(kBoxSize + slide, kBoxSize), 150, 2);

  for (int k = 0; k < kFrames; ++k) {
    const int s = kSlidePx * k;
    cv::Mat left(kHeight, kWidth, CV_8UC1), right(kHeight, kWidth, CV_8UC1);
    for (int v = 0; v < kHeight; ++v) {
      const bool box_row = v >= kBoxV0 && v < kBoxV0 + kBoxSize;
      for (int u = 0; u < kWidth; ++u) {
        // The box is nearer, so where it covers a pixel it hides the plane (occlusion falls out of the test order).
        const int ul = u, ur = u + box_d;
        left.at<uint8_t>(v, u) = (box_row && ul >= kBoxU0 && ul < kBoxU0 + kBoxSize)
                                     ? box.at<uint8_t>(v - kBoxV0, ul - kBoxU0 + s)
                                     : plane.at<uint8_t>(v, u + s);
        right.at<uint8_t>(v, u) = (box_row && ur >= kBoxU0 && ur < kBoxU0 + kBoxSize)
                                      ? box.at<uint8_t>(v - kBoxV0, ur - kBoxU0 + s)
                                      : plane.at<uint8_t>(v, u + plane_d + s);
      }
    }
    char name[64];
    const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 9};
    std::snprintf(name, sizeof(name), "/left_%04d.png", k);
    if (!cv::imwrite(dir + name, left, png)) return 1;
    std::snprintf(name, sizeof(name), "/right_%04d.png", k);
    if (!cv::imwrite(dir + name, right, png)) return 1;
  }
  writeCalibration(dir + "/left.yaml", "gripper_stereo_left", 0.0);
  writeCalibration(dir + "/right.yaml", "gripper_stereo_right", -kFocal * kBaseline);
  std::printf("wrote %d pairs: plane at %.2f m (disparity %d px), box face at %.2f m (disparity %d px)\n", kFrames,
              kPlaneDepth, plane_d, kBoxDepth, box_d);
  return 0;
}
