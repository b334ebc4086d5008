// Our stereo chain against Debian's stereo_image_proc (its StereoProcessor: image_proc rectification, disparity and
// points2, exactly what its nodelets run) on the same frames, one core, same algorithm and disparity range.
// Frames: test/data/replay (640 x 480, a plane at 0.20 m and a box face at 0.12 m; the depths are known exactly).
// Prints Google Benchmark's table (per stage and whole chain: CPU time per frame, frames per second), then the
// depth accuracy of both clouds against the known depths.
#include "../src/nodelets/common.h"
#include "gripper_stereo_driver/cloud.h"
#include "gripper_stereo_driver/disparity.h"
#include "gripper_stereo_driver/rectifier.h"

#include <benchmark/benchmark.h>
#include <camera_calibration_parsers/parse.h>
#include <image_geometry/stereo_camera_model.h>
#include <ros/package.h>
#include <sensor_msgs/image_encodings.h>
#include <stereo_image_proc/processor.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

using namespace gripper_stereo_driver;

namespace {

struct Frames {
  std::vector<sensor_msgs::ImageConstPtr> left, right;
  sensor_msgs::CameraInfo left_info, right_info;
  image_geometry::StereoCameraModel model;
  DisparityParams params;  // near-field defaults: BM, window 15, [16, 112)

  Frames() {
    const std::string dir = ros::package::getPath("gripper_stereo_driver") + "/test/data/replay/";
    std::string name;
    if (!camera_calibration_parsers::readCalibration(dir + "left.yaml", name, left_info) ||
        !camera_calibration_parsers::readCalibration(dir + "right.yaml", name, right_info))
      throw std::runtime_error("cannot read the calibrations in " + dir);
    left_info.header.frame_id = right_info.header.frame_id = "left";
    model.fromCameraInfo(left_info, right_info);
    for (int i = 0; i < 5; ++i) {
      char file[32];
      std::snprintf(file, sizeof(file), "%04d.png", i);
      left.push_back(load(dir + "left_" + file));
      right.push_back(load(dir + "right_" + file));
    }
  }
  static sensor_msgs::ImageConstPtr load(const std::string& path) {
    const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (img.empty()) throw std::runtime_error("cannot read " + path);
    cv::Mat view;
    std_msgs::Header h;
    h.frame_id = "left";
    sensor_msgs::ImagePtr msg = newImage(h, sensor_msgs::image_encodings::MONO8, img.rows, img.cols, CV_8UC1, view);
    img.copyTo(view);
    return msg;
  }
};

Frames& frames() {
  static Frames f;
  return f;
}

/// Our chain as the nodelets run it, on one frame: debayer/convert, rectify both (and the left colour image),
/// match, disparity to float (the DisparityImage), cloud.
struct OurChain {
  Rectifier rect[2];
  DisparityMatcher matcher;
  StereoCalibration stereo;
  std::vector<CloudPoint> cloud;
  cv::Mat mono[2], rectified[2], colour, colour_rect, fixed, disparity;

  OurChain() : matcher(frames().params) {
    std::string error;
    rect[0].setCalibration(toCalibration(frames().left_info), error);
    rect[1].setCalibration(toCalibration(frames().right_info), error);
    stereo = StereoCalibration::fromPair(rect[0].calibration(), rect[1].calibration());
    cloud.resize(640 * 480);
  }
  void rectifyPair(int i) {
    std::string error;
    const sensor_msgs::ImageConstPtr img[2] = {frames().left[i], frames().right[i]};
    for (int k = 0; k < 2; ++k) {
      const cv::Mat raw = viewOf(*img[k], error);
      debayer(raw, parseEncoding(img[k]->encoding), mono[k], k == 0 ? &colour : nullptr, error);
      rect[k].rectify(mono[k], rectified[k]);
    }
    rect[0].rectify(colour, colour_rect);
  }
  void match() {
    matcher.compute(rectified[0], rectified[1], fixed);
    disparityToFloat(fixed, matcher.invalidValue(), disparity);
  }
  void points() {
    disparityToCloud(disparity, matcher.params().min_disparity, stereo, colour_rect, CloudLimits(), cloud.data());
  }
};

/// stereo_image_proc configured like our chain.
struct TheirChain {
  stereo_image_proc::StereoProcessor processor;
  stereo_image_proc::StereoImageSet set;
  TheirChain() {
    const DisparityParams& p = frames().params;
    processor.setStereoType(stereo_image_proc::StereoProcessor::BM);
    processor.setPreFilterSize(p.prefilter_size);
    processor.setPreFilterCap(p.prefilter_cap);
    processor.setCorrelationWindowSize(p.correlation_window_size);
    processor.setMinDisparity(p.min_disparity);
    processor.setDisparityRange(p.disparity_range);
    processor.setUniquenessRatio(static_cast<float>(p.uniqueness_ratio));
    processor.setTextureThreshold(p.texture_threshold);
    processor.setSpeckleSize(p.speckle_size);
    processor.setSpeckleRange(p.speckle_range);
  }
  // Its nodelets: image_proc's debayer + rectify (mono and colour for the left, mono for the right), then disparity,
  // then point_cloud2.
  int flags() const {
    using P = stereo_image_proc::StereoProcessor;
    return P::LEFT_RECT | P::LEFT_RECT_COLOR | P::RIGHT_RECT | P::DISPARITY | P::POINT_CLOUD2;
  }
  void all(int i) { processor.process(frames().left[i], frames().right[i], frames().model, set, flags()); }
};

void setup() { cv::setNumThreads(1); }

void BM_Ours_Chain(benchmark::State& state) {
  setup();
  OurChain c;
  int i = 0;
  for (auto _ : state) {
    c.rectifyPair(i);
    c.match();
    c.points();
    i = (i + 1) % 5;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_Ours_Rectify(benchmark::State& state) {
  setup();
  OurChain c;
  int i = 0;
  for (auto _ : state) c.rectifyPair(i++ % 5);
  state.SetItemsProcessed(state.iterations());
}
void BM_Ours_Disparity(benchmark::State& state) {
  setup();
  OurChain c;
  c.rectifyPair(0);
  for (auto _ : state) c.match();
  state.SetItemsProcessed(state.iterations());
}
/// The matcher in row bands on state.range(0) threads (DisparityParams::threads; the figures above are one core's).
void BM_Ours_DisparityBands(benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  OurChain c;
  DisparityParams p = c.matcher.params();
  p.threads = static_cast<int>(state.range(0));
  c.matcher.setParams(p);
  c.rectifyPair(0);
  for (auto _ : state) c.match();
  state.SetItemsProcessed(state.iterations());
  cv::setNumThreads(1);
}
void BM_Ours_Cloud(benchmark::State& state) {
  setup();
  OurChain c;
  c.rectifyPair(0);
  c.match();
  for (auto _ : state) c.points();
  state.SetItemsProcessed(state.iterations());
}
void BM_StereoImageProc_Chain(benchmark::State& state) {
  setup();
  TheirChain t;
  int i = 0;
  for (auto _ : state) t.all(i++ % 5);
  state.SetItemsProcessed(state.iterations());
}
void BM_StereoImageProc_Rectify(benchmark::State& state) {
  setup();
  TheirChain t;
  using P = stereo_image_proc::StereoProcessor;
  int i = 0;
  for (auto _ : state) {
    t.processor.process(frames().left[i], frames().right[i], frames().model, t.set,
                        P::LEFT_RECT | P::LEFT_RECT_COLOR | P::RIGHT_RECT);
    i = (i + 1) % 5;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_StereoImageProc_Disparity(benchmark::State& state) {
  setup();
  TheirChain t;
  using P = stereo_image_proc::StereoProcessor;
  t.processor.process(frames().left[0], frames().right[0], frames().model, t.set,
                      P::LEFT_RECT | P::LEFT_RECT_COLOR | P::RIGHT_RECT);
  for (auto _ : state) t.processor.processDisparity(t.set.left.rect, t.set.right.rect, frames().model, t.set.disparity);
  state.SetItemsProcessed(state.iterations());
}
void BM_StereoImageProc_Cloud(benchmark::State& state) {
  setup();
  TheirChain t;
  t.all(0);
  for (auto _ : state)
    t.processor.processPoints2(t.set.disparity, t.set.left.rect_color, t.set.left.color_encoding, frames().model,
                               t.set.points2);
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_Ours_Rectify)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ours_Disparity)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ours_DisparityBands)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Ours_Cloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ours_Chain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoImageProc_Rectify)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoImageProc_Disparity)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoImageProc_Cloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoImageProc_Chain)->Unit(benchmark::kMillisecond);

/// Depth errors of an organised cloud (x, y, z floats at the start of each point) against the recorded scene.
void accuracy(const char* name, const uint8_t* data, size_t point_step) {
  std::vector<double> errors;
  int pixels = 0;
  for (int v = 20; v < 460; ++v)
    for (int u = 140; u < 620; ++u) {
      // Known depth: box face (columns 260-379, rows 180-299) at 0.12 m, the plane at 0.20 m; skip 10 px bands at
      // the box's edges (and the plane it hides from the right camera) where windows straddle two depths.
      const bool box = u >= 270 && u < 370 && v >= 190 && v < 290;
      const bool band = u >= 250 - 32 && u < 390 && v >= 170 && v < 310;
      if (band && !box) continue;
      ++pixels;
      float z;
      std::memcpy(&z, data + (static_cast<size_t>(v) * 640 + u) * point_step + 8, sizeof(z));
      if (std::isfinite(z)) errors.push_back(std::abs(z - (box ? 0.12 : 0.20)));
    }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? NAN : errors[errors.size() / 2];
  const double p95 = errors.empty() ? NAN : errors[errors.size() * 95 / 100];
  std::printf("%-18s valid %5.1f %%  median |error| %.3f mm  95th percentile %.3f mm\n", name,
              100.0 * errors.size() / pixels, median * 1e3, p95 * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  setup();
  std::printf("\nDepth accuracy against the known scene (frame 0):\n");
  OurChain ours;
  ours.rectifyPair(0);
  ours.match();
  ours.points();
  accuracy("ours", reinterpret_cast<const uint8_t*>(ours.cloud.data()), sizeof(CloudPoint));
  TheirChain theirs;
  theirs.all(0);
  accuracy("stereo_image_proc", theirs.set.points2.data.data(), theirs.set.points2.point_step);
  std::printf("matcher: %s\n", ours.matcher.usesFastPath() ? "ours (AVX2)" : "OpenCV (no AVX2 on this CPU)");
  return 0;
}
