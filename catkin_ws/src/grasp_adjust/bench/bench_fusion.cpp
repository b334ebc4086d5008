// Insertion speed of the fused map (CloudFusion, 5 mm voxels) against liboctomap's own insertPointCloud on the same
// clouds in the same run: a gripper view (640 x 480, 90 deg, 0.25 m above a cluttered table, 0.6 m range) and a
// head view (640 x 480, 45 deg, 0.85 m away, 1.5 m range). Every insertion goes into a fresh map. Prints Google
// Benchmark's table (points/s counters), then the speed-ups measured in the same run.
#include "grasp_adjust/cloud_fusion.h"

#include "../test/synthetic_scene.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <string>

using namespace grasp_adjust;
namespace gt = grasp_adjust::testing;

namespace {

struct View {
  const char* name;
  std::vector<Eigen::Vector3f> points;  // world frame, finite
  Eigen::Vector3f origin;
  double max_range;
};

View render(const char* name, const Eigen::Vector3d& eye, double focal, double max_range) {
  const Eigen::Isometry3d camera = gt::lookAt(eye, Eigen::Vector3d(0, 0, 0));
  const auto cloud = gt::renderCloud(gt::clutteredTabletop(), camera, 640, 480, focal, 2.0, 0.0005, 1);
  View v{name, {}, camera.translation().cast<float>(), max_range};
  for (const auto& p : cloud)
    if (std::isfinite(p.z)) v.points.push_back((camera * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
  return v;
}

const std::vector<View>& views() {
  static const std::vector<View> v = {render("gripper", Eigen::Vector3d(0.0, 0.0, 0.25), 320.0, 0.6),
                                      render("head", Eigen::Vector3d(-0.6, 0.0, 0.6), 772.0, 1.5)};
  return v;
}

enum Method { kOctomapPlain, kOctomapDiscretised, kFusion };
const char* kMethodNames[] = {"octomap insertPointCloud", "octomap insertPointCloud(discretize)",
                              "CloudFusion::insert"};

/// One insertion of @p v by @p method into a fresh map, or one already holding @p before; returns its wall time (s).
/// The map's construction, filling and destruction are not timed.
double insertOnce(const View& v, Method method, const View* before = nullptr) {
  const FusionParams params;
  std::unique_ptr<CloudFusion> fusion;
  std::unique_ptr<octomap::OcTree> tree;
  octomap::Pointcloud scan;
  if (method == kFusion) {
    fusion = std::make_unique<CloudFusion>(params);
  } else {
    tree = std::make_unique<octomap::OcTree>(params.resolution);
    tree->setProbHit(params.probability_hit);
    tree->setProbMiss(params.probability_miss);
  }
  if (before && fusion) fusion->insert(before->points, before->origin, before->max_range);
  if (before && tree) {
    octomap::Pointcloud first;
    for (const auto& p : before->points) first.push_back(p.x(), p.y(), p.z());
    tree->insertPointCloud(first, octomap::point3d(before->origin.x(), before->origin.y(), before->origin.z()),
                           before->max_range, false, method == kOctomapDiscretised);
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (method == kFusion) {
    fusion->insert(v.points, v.origin, v.max_range);
  } else {
    // The conversion to OctoMap's cloud is timed too: CloudFusion::insert takes Eigen points and does it inside.
    scan.reserve(v.points.size());
    for (const auto& p : v.points) scan.push_back(p.x(), p.y(), p.z());
    tree->insertPointCloud(scan, octomap::point3d(v.origin.x(), v.origin.y(), v.origin.z()), v.max_range, false,
                           method == kOctomapDiscretised);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_Insert(benchmark::State& state) {
  const View& v = views()[state.range(0)];
  const Method method = static_cast<Method>(state.range(1));
  for (auto _ : state) state.SetIterationTime(insertOnce(v, method));
  state.SetLabel(std::string(v.name) + ", " + kMethodNames[method]);
  state.counters["points"] = static_cast<double>(v.points.size());
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(v.points.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Insert)
    ->ArgsProduct({{0, 1}, {kOctomapPlain, kOctomapDiscretised, kFusion}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void printSpeedups() {
  std::printf("\n");
  // Each view into a fresh map, then the gripper view into a map already holding the head view (fusion's case).
  const View& gripper = views()[0];
  const View& head = views()[1];
  const struct {
    const View* view;
    const View* before;
    const char* name;
  } cases[] = {{&gripper, nullptr, "gripper view"},
               {&head, nullptr, "head view"},
               {&gripper, &head, "gripper view into the head's map"}};
  for (const auto& k : cases) {
    double best[3];
    for (int m = 0; m < 3; ++m) {
      best[m] = 1e9;
      for (int rep = 0; rep < 5; ++rep)
        best[m] = std::min(best[m], insertOnce(*k.view, static_cast<Method>(m), k.before));
    }
    std::printf(
        "%s, %zu points: octomap %.1f ms, octomap discretised %.1f ms, CloudFusion %.1f ms "
        "(%.2f M points/s): %.1fx plain, %.1fx discretised\n",
        k.name, k.view->points.size(), best[0] * 1e3, best[1] * 1e3, best[2] * 1e3,
        k.view->points.size() / best[2] * 1e-6, best[0] / best[2], best[1] / best[2]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // The summary times every method; a run narrowed with --benchmark_filter (e.g. to profile one) skips it.
  bool filtered = false;
  for (int i = 1; i < argc; ++i) filtered |= std::string(argv[i]).rfind("--benchmark_filter", 0) == 0;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  if (!filtered) printSpeedups();
  return 0;
}
