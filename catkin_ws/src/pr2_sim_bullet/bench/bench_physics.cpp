// Physics speed of the simulator without rendering: the target is a real-time factor >= 10 on one core for
// a 20-object scene. Prints the real-time factor and the resident memory after loading.
#include "pr2_sim_bullet/scene_generator.h"
#include "pr2_sim_bullet/urdf_loader.h"
#include "pr2_sim_bullet/world.h"

#include <benchmark/benchmark.h>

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

/// 20 objects packed on the table and the gripper closing on the one in front, so contacts and the finger drives
/// are in the measurement.
void BM_PhysicsRealTimeFactor(benchmark::State& state) {
  GeneratorParams params;
  params.objects = static_cast<int>(state.range(0));
  params.region_size = 0.6;
  params.table.centre = Eigen::Vector2d(0.6, 0.0);
  params.region_centre = Eigen::Vector2d(0.6, 0.0);
  const SceneDescription scene = generatePacked(7, params);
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

}  // namespace

BENCHMARK_MAIN();
