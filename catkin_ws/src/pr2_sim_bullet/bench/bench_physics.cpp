// Speed of the simulator on one core: physics without rendering (target: real-time factor >= 10 for a 20-object
// scene) and stereo pair rendering (target: >= 60 pairs per second for the same scene). Prints the figures and the
// resident memory.
#include "pr2_sim_bullet/renderer.h"
#include "pr2_sim_bullet/scene_generator.h"
#include "pr2_sim_bullet/urdf_loader.h"
#include "pr2_sim_bullet/world.h"

#include <benchmark/benchmark.h>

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

/// Both gripper cameras (WGE100 model, 30 mm baseline) with the projector on, 20 objects and the hand in view:
/// one projector pass and two camera passes per pair, read back and remapped through the distortion.
void BM_StereoPairRender(benchmark::State& state) {
  World world;
  world.setGripper(loadGripperUrdf(std::string(URDF_DIR) + "/pr2_gripper.urdf"),
                   Eigen::Isometry3d(Eigen::Translation3d(0.2, 0.0, 0.95)));
  world.load(packedScene(static_cast<int>(state.range(0))));
  Renderer renderer;
  const CameraModel camera = CameraModel::wge100Gripper();
  // Looking forward and down at the table from above the palm.
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  left.linear() << 0, -0.7071, 0.7071, -1, 0, 0, 0, -0.7071, -0.7071;
  left.translation() = Eigen::Vector3d(0.25, 0.015, 1.0);
  const Eigen::Isometry3d right = left * Eigen::Translation3d(0.03, 0, 0);
  ProjectorSpec projector;
  projector.pose = left * Eigen::Translation3d(0.015, 0.02, 0);
  const std::vector<VisualPart> parts = world.visuals();
  for (auto _ : state) {
    RenderOutput l = renderer.render(camera, left, parts, &projector);
    RenderOutput r = renderer.render(camera, right, parts, &projector);
    benchmark::DoNotOptimize(l.colour.data);
    benchmark::DoNotOptimize(r.colour.data);
  }
  state.counters["parts"] = static_cast<double>(parts.size());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rss_MB"] = residentMegabytes();
}
BENCHMARK(BM_StereoPairRender)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // One core: llvmpipe would otherwise rasterise on every core of the machine.
  setenv("LP_NUM_THREADS", "1", 0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
