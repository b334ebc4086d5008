// Speed of the simulator on one core: physics without rendering (target: real-time factor >= 10 for a 20-object
// scene) and stereo pair rendering (target: >= 60 pairs per second for the same scene). Prints the figures and the
// resident memory.
#include "pr2_sim_bullet/bilinear_remap.h"
#include "pr2_sim_bullet/renderer.h"
#include "pr2_sim_bullet/scene_generator.h"
#include "pr2_sim_bullet/stereo_rig.h"
#include "pr2_sim_bullet/urdf_loader.h"
#include "pr2_sim_bullet/world.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace pr2_sim_bullet;

namespace {

double residentMegabytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
  }
  return 0;
}

SceneDescription packedScene(int objects) {
  GeneratorParams params;
  params.objects = objects;
  params.region_size = 0.6;
  params.table.centre = Eigen::Vector2d(0.6, 0.0);
  params.region_centre = Eigen::Vector2d(0.6, 0.0);
  return generatePacked(7, params);
}

/// 20 objects packed on the table and the gripper closing on the one in front, so contacts and the finger drives
/// are in the measurement.
void BM_PhysicsRealTimeFactor(benchmark::State& state) {
  const SceneDescription scene = packedScene(static_cast<int>(state.range(0)));
  World world;
  world.setGripper(loadGripperUrdf(std::string(URDF_DIR) + "/pr2_gripper.urdf"),
                   Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 0.85)));
  world.load(scene);
  world.startMove(Eigen::Isometry3d(Eigen::Translation3d(0.25, 0.0, 0.80)), 0.1, false);
  world.commandFingers(0.0, 50);
  const int steps = 240;  // one simulated second per iteration
  for (auto _ : state) world.step(steps);
  const double simulated = static_cast<double>(state.iterations()) * steps * world.params().time_step;
  state.counters["objects"] = static_cast<double>(scene.objects.size());
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rss_MB"] = residentMegabytes();
}
BENCHMARK(BM_PhysicsRealTimeFactor)->Arg(20)->Unit(benchmark::kMillisecond);

/// The gripper's stereo rig (WGE100 model, 30 mm baseline, the URDF's camera mount) at the paper's top pregrasp
/// over the middle of 20 packed objects, with the projector on: one projector pass and two camera passes per pair,
/// read back and remapped through the distortion. Arg 1: also the ground-truth depth images. Arg 2: also the raw
/// sensor images (noise, quantisation, Bayer mosaic), as the simulator nodelet publishes them.
void BM_StereoPairRender(benchmark::State& state) {
  World world;
  // Fingers pointing down, fingertips 18 cm above the table top (0.75 m): frame G 0.186 m above them.
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  palm.translation() = Eigen::Vector3d(0.6, 0.0, 0.75 + 0.18 + 0.186);
  world.setGripper(loadGripperUrdf(std::string(URDF_DIR) + "/pr2_gripper.urdf"), palm);
  world.load(packedScene(static_cast<int>(state.range(0))));
  Renderer renderer;
  StereoRig rig(renderer, CameraModel::wge100Gripper());
  rig.setMode(ProjectorMode::kOn);
  const bool depth = state.range(1) != 0, raw = state.range(2) != 0;
  for (auto _ : state) {
    const StereoFrame frame = rig.capture(world, depth);
    if (raw) {
      const cv::Mat left = toRawImage(frame.left.colour, true, 2.0, static_cast<uint32_t>(frame.sequence * 2 + 1));
      const cv::Mat right = toRawImage(frame.right.colour, true, 2.0, static_cast<uint32_t>(frame.sequence * 2 + 2));
      benchmark::DoNotOptimize(left.data);
      benchmark::DoNotOptimize(right.data);
    }
    benchmark::DoNotOptimize(frame.left.colour.data);
  }
  state.counters["parts"] = static_cast<double>(world.visuals().size());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rss_MB"] = residentMegabytes();
}
BENCHMARK(BM_StereoPairRender)
    ->ArgNames({"objects", "depth", "raw"})
    ->Args({20, 0, 0})
    ->Args({20, 1, 0})
    ->Args({20, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The distortion applied to each rendered colour image (the WGE100's RGBA canvas to its 640 x 480 RGB image). Arg 0:
/// cv::remap (its fixed-point maps, prepared once as the renderer did) and cv::cvtColor to drop the alpha; 1: our
/// BilinearRemap.
void BM_ColourRemap(benchmark::State& state) {
  const CanvasMaps maps = canvasMaps(CameraModel::wge100Gripper(), RenderParams().canvas_scale);
  cv::Mat rgba(maps.canvas, CV_8UC4);
  cv::RNG(3).fill(rgba, cv::RNG::UNIFORM, 0, 256);
  cv::Mat xy, fraction;
  cv::convertMaps(maps.map_x, maps.map_y, xy, fraction, CV_16SC2, false);
  const BilinearRemap remap(maps.map_x, maps.map_y, maps.canvas);
  for (auto _ : state) {
    cv::Mat rgb;
    if (state.range(0) == 0) {
      cv::Mat remapped;
      cv::remap(rgba, remapped, xy, fraction, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
      cv::cvtColor(remapped, rgb, cv::COLOR_RGBA2RGB);
    } else {
      remap.apply(rgba, rgb);
    }
    benchmark::DoNotOptimize(rgb.data);
  }
}
BENCHMARK(BM_ColourRemap)->ArgNames({"ours"})->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // One core: llvmpipe would otherwise rasterise on every core of the machine, OpenCV remap on a thread pool.
  setenv("LP_NUM_THREADS", "0", 0);
  cv::setNumThreads(0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
