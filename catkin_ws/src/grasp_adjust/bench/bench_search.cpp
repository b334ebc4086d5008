// Speed of grasp_adjust on the benchmark cloud: a 640 x 480 organised cloud of a cluttered tabletop (table
// plus five boxes and cylinders) seen from 0.25 m, single thread. Prints Google Benchmark's table, then the speed-up
// of the fast evaluator over the brute-force one measured in the same run.
#include "grasp_adjust/grasp_search.h"

#include "../test/synthetic_scene.h"

#include <benchmark/benchmark.h>
#include <pcl/common/transforms.h>

#include <chrono>
#include <cstdio>

using namespace grasp_adjust;
namespace gt = grasp_adjust::testing;

namespace {

const Eigen::Vector3d kPivotG(0.16, 0, 0);

struct Fixture {
  pcl::PointCloud<pcl::PointXYZ> sensor;
  Eigen::Isometry3d camera;
  PoseFrame frame{Eigen::Isometry3d::Identity(), kPivotG};
  GripperModel model;
  PreparedCloud::Ptr local_cloud, global_cloud;

  Fixture() {
    camera = gt::lookAt({0, 0, 0.25}, {0, 0, 0});
    sensor = gt::renderCloud(gt::clutteredTabletop(), camera, 640, 480, 320.0, 1.5, 0.0005, 1);
    // Top grasp over the box in the middle of the table, 1 cm off and rotated a little.
    frame = PoseFrame(gt::topGrasp({0.01, 0.0, 0.07}, 0.1, kPivotG), kPivotG);
    local_cloud = prepare(SearchMode::kLocal);
    global_cloud = prepare(SearchMode::kGlobal);
  }
  PreparedCloud::Ptr prepare(SearchMode mode) const {
    return prepareCloud(sensor, camera.cast<float>(), PrepareParams(), true, 0.0,
                        searchRegion(mode, frame, model, SearchParams()));
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Normals(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(computeNormals(f.sensor, PrepareParams()));
  state.counters["points"] = static_cast<double>(f.sensor.size());
}
BENCHMARK(BM_Normals)->Unit(benchmark::kMillisecond);

void BM_PrepareAfterNormals(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto with_normals = computeNormals(f.sensor, PrepareParams());
  pcl::PointCloud<pcl::PointNormal> world;
  pcl::transformPointCloudWithNormals(*with_normals, world, f.camera.cast<float>().matrix());
  const Region region = searchRegion(SearchMode::kLocal, f.frame, f.model, SearchParams());
  size_t kept = 0;
  for (auto _ : state) {
    PreparedCloud cloud(world, PrepareParams(), true, 0.0, region);
    kept = cloud.size();
  }
  state.counters["points_out"] = static_cast<double>(kept);
}
BENCHMARK(BM_PrepareAfterNormals)->Unit(benchmark::kMillisecond);

/// The whole preparation (normals to index) for a local and a global search's region, on the image rectangle of
/// the region (PrepareParams::crop_image, the default) against the whole image.
void prepareWhole(benchmark::State& state, SearchMode mode, bool crop_image) {
  const Fixture& f = fixture();
  PrepareParams pp;
  pp.crop_image = crop_image;
  const Region region = searchRegion(mode, f.frame, f.model, SearchParams());
  size_t kept = 0;
  for (auto _ : state) kept = prepareCloud(f.sensor, f.camera.cast<float>(), pp, true, 0.0, region)->size();
  state.counters["points_out"] = static_cast<double>(kept);
}
void BM_PrepareLocalRectangle(benchmark::State& state) { prepareWhole(state, SearchMode::kLocal, true); }
void BM_PrepareLocalWholeImage(benchmark::State& state) { prepareWhole(state, SearchMode::kLocal, false); }
void BM_PrepareGlobalRectangle(benchmark::State& state) { prepareWhole(state, SearchMode::kGlobal, true); }
void BM_PrepareGlobalWholeImage(benchmark::State& state) { prepareWhole(state, SearchMode::kGlobal, false); }
BENCHMARK(BM_PrepareLocalRectangle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrepareLocalWholeImage)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrepareGlobalRectangle)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PrepareGlobalWholeImage)->Unit(benchmark::kMillisecond);

/// The hand filter (removeHandPoints) on the whole 640 x 480 cloud, the camera at the gripper camera's mount
/// (pr2_sim_bullet's URDF): the points inside the padded boxes and those seen through the boxes.
void BM_RemoveHandPoints(benchmark::State& state) {
  const Fixture& f = fixture();
  Eigen::Isometry3f gripper_from_sensor = Eigen::Isometry3f::Identity();
  gripper_from_sensor.translation() = Eigen::Vector3f(0.05f, 0.015f, 0.10f);
  gripper_from_sensor.linear() =
      (Eigen::AngleAxisf(-1.5708f, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(-2.1642f, Eigen::Vector3f::UnitX()))
          .toRotationMatrix();
  size_t removed = 0;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (auto _ : state) {
    state.PauseTiming();
    cloud = f.sensor;
    state.ResumeTiming();
    removed = removeHandPoints(cloud, f.model, gripper_from_sensor, 0.01f);
  }
  state.counters["points"] = static_cast<double>(f.sensor.size());
  state.counters["removed"] = static_cast<double>(removed);
}
BENCHMARK(BM_RemoveHandPoints)->Unit(benchmark::kMillisecond);

void runSearch(benchmark::State& state, SearchMode mode, const PreparedCloud::Ptr& cloud,
               const SearchParams& params = SearchParams()) {
  const Fixture& f = fixture();
  size_t evals = 0, results = 0, rebuilds = 0, cache = 0, revisits = 0;
  for (auto _ : state) {
    GraspEvaluator ev(f.model, cloud, f.frame, EvaluationParams());
    const SearchOutcome out = search(ev, mode, params);
    evals = out.evaluations;
    revisits = out.revisits;
    results = out.results.size();
    rebuilds = ev.viewsBuilt();
    cache = ev.totalVisited() / std::max<size_t>(1, ev.evaluations());
  }
  state.counters["revisits"] = static_cast<double>(revisits);
  state.counters["mean_visited"] = static_cast<double>(cache);
  state.counters["views"] = static_cast<double>(rebuilds);
  state.counters["evaluations"] = static_cast<double>(evals);
  state.counters["results"] = static_cast<double>(results);
  state.counters["cloud_points"] = static_cast<double>(cloud->size());
}

void BM_LocalSearch(benchmark::State& state) { runSearch(state, SearchMode::kLocal, fixture().local_cloud); }
BENCHMARK(BM_LocalSearch)->Unit(benchmark::kMillisecond);

void BM_GlobalSearch(benchmark::State& state) { runSearch(state, SearchMode::kGlobal, fixture().global_cloud); }
BENCHMARK(BM_GlobalSearch)->Unit(benchmark::kMillisecond);

/// The paper's search, without our face starts, every-start-yaw deep set, slide into the target box and approach
/// turn bound: what they cost.
SearchParams paperSearch() {
  SearchParams p;
  p.face_yaws = 0;
  p.deep_every_start_yaw = false;
  p.advance_into_target = false;
  p.max_approach_turn = M_PI;
  return p;
}
void BM_LocalSearchPaper(benchmark::State& state) {
  runSearch(state, SearchMode::kLocal, fixture().local_cloud, paperSearch());
}
BENCHMARK(BM_LocalSearchPaper)->Unit(benchmark::kMillisecond);
void BM_GlobalSearchPaper(benchmark::State& state) {
  runSearch(state, SearchMode::kGlobal, fixture().global_cloud, paperSearch());
}
BENCHMARK(BM_GlobalSearchPaper)->Unit(benchmark::kMillisecond);

/// Evaluations per second of both evaluators on the poses of a local descent.
void printSpeedup() {
  const Fixture& f = fixture();
  GraspEvaluator ev(f.model, f.local_cloud, f.frame, EvaluationParams());
  std::vector<PoseOffset> poses;
  for (int i = 0; i < 400; ++i) {
    PoseOffset s;
    s.translation = Eigen::Vector3d(0.002 * ((i % 5) - 2), 0.002 * ((i / 5 % 5) - 2), 0.002 * ((i / 25 % 4) - 2));
    s.yaw = 0.05 * ((i / 100) - 2);
    poses.push_back(s);
  }
  auto time = [&](bool fast) {
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int rep = 0; rep < 5; ++rep) {
      for (const PoseOffset& s : poses) sink += (fast ? ev.evaluate(s) : ev.evaluateBruteForce(s)).value[0];
    }
    benchmark::DoNotOptimize(sink);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / (5.0 * poses.size());
  };
  const double slow = time(false), fast = time(true);
  std::printf("\nevaluator on %zu points: brute force %.1f us, fast %.2f us per pose: speed-up %.0fx\n",
              f.local_cloud->size(), slow * 1e6, fast * 1e6, slow / fast);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("benchmark cloud: %zu points (640 x 480), prepared: %zu (local), %zu (global)\n", fixture().sensor.size(),
              fixture().local_cloud->size(), fixture().global_cloud->size());
  benchmark::RunSpecifiedBenchmarks();
  printSpeedup();
  return 0;
}
