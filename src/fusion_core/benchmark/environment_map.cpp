// Cost of the environment maps (thesis chapter 4) on one core:
//   CellUpdate       cells per second of LocalMap::assimilate on a fixed set of cells, and in
//                    the same run OctoMap's OcTree::updateNode on the same cells (map_cells_per_s,
//                    octomap_cells_per_s, ratio; *_lazy: updateNode with lazy_eval and one
//                    updateInnerOccupancy). Target: ratio >= 5.
//   BeltSweep        one sweep of the thesis's 12-sonar belt (7 front, 2 per side, 1 rear; 25 deg
//                    cones; 10 cm cells; ranges to 5 m) into the ring's local map; *Fused adds the
//                    patch to the global map. Target: <= 0.25 ms per sweep, no allocation.
//   Memory100m       bytes of a 100 x 100 m map at 10 cm with two sensors (two local maps and the
//                    global map). Target: <= 64 MB.
//
//   taskset -c 1 fusion_core_bench_environment_map
#include "fusion_core/environment/environment_map_config.h"
#include "fusion_core/environment/global_map.h"
#include "fusion_core/environment/local_map.h"
#include "fusion_core/environment/sensor_model.h"

#include <octomap/OcTree.h>

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "allocation_counter.h"

namespace fe = fusion_core::environment;

namespace {

const fe::GridGeometry kGeometry(0.10);

struct Point {
  double x, y;
};

// The same cells for both maps: random points over a 20 x 20 m area.
std::vector<Point> cellSet(std::size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Point> points(n);
  for (Point& p : points) p = {u(rng), u(rng)};
  return points;
}

constexpr float kUpdate = 0.85f;  // logit(0.7): OctoMap's default hit update

void BM_CellUpdate(benchmark::State& state) {
  const std::vector<Point> points = cellSet(static_cast<std::size_t>(state.range(0)));
  fe::LocalMap map(kGeometry, fe::LocalMapParams{});
  map.reserve(kGeometry.boxOf(-10.0, -10.0, 10.0, 10.0));
  octomap::OcTree tree(kGeometry.resolution());
  const fe::QuantizedReliability reliability = fe::QuantizedReliability::from({0.9f, 0.1f});
  // Warm-up: both structures hold every cell before timing (steady state, no node creation).
  for (const Point& p : points) {
    map.assimilate(kGeometry.cellOf(p.x, p.y), kUpdate, reliability);
    tree.updateNode(p.x, p.y, 0.05, kUpdate);
  }
  double map_seconds = 0.0, octomap_seconds = 0.0, lazy_seconds = 0.0;
  float sign = -1.0f;
  for (auto _ : state) {
    sign = -sign;  // alternate so that neither saturates into a no-op
    const auto t0 = std::chrono::steady_clock::now();
    for (const Point& p : points) {
      map.assimilate(kGeometry.cellOf(p.x, p.y), sign * kUpdate, reliability);
    }
    benchmark::ClobberMemory();
    const auto t1 = std::chrono::steady_clock::now();
    for (const Point& p : points) tree.updateNode(p.x, p.y, 0.05, sign * kUpdate);
    benchmark::ClobberMemory();
    const auto t2 = std::chrono::steady_clock::now();
    // OctoMap's fastest mode: leaves only, inner nodes updated once at the end.
    for (const Point& p : points) tree.updateNode(p.x, p.y, 0.05, -sign * kUpdate, true);
    tree.updateInnerOccupancy();
    benchmark::ClobberMemory();
    const auto t3 = std::chrono::steady_clock::now();
    map_seconds += std::chrono::duration<double>(t1 - t0).count();
    octomap_seconds += std::chrono::duration<double>(t2 - t1).count();
    lazy_seconds += std::chrono::duration<double>(t3 - t2).count();
  }
  const double updates = static_cast<double>(points.size()) * state.iterations();
  state.counters["map_cells_per_s"] = updates / map_seconds;
  state.counters["octomap_cells_per_s"] = updates / octomap_seconds;
  state.counters["ratio"] = octomap_seconds / map_seconds;
  state.counters["octomap_lazy_cells_per_s"] = updates / lazy_seconds;
  state.counters["ratio_lazy"] = lazy_seconds / map_seconds;
}
BENCHMARK(BM_CellUpdate)->Arg(100000)->Unit(benchmark::kMillisecond);

// The thesis robot's ultrasonic belt: 7 front, 2 on each side, 1 rear, on a 65 cm robot.
std::vector<fe::SensorPose> beltMounts() {
  std::vector<fe::SensorPose> mounts;
  const double r = 0.325;
  for (int i = -3; i <= 3; ++i) {
    const double a = i * 25.0 * M_PI / 180.0;  // front arc, 25 deg apart (one cone each)
    mounts.push_back({r * std::cos(a), r * std::sin(a), a});
  }
  for (double side : {1.0, -1.0}) {
    for (double x : {0.15, -0.15}) mounts.push_back({x, side * r, side * 0.5 * M_PI});
  }
  mounts.push_back({-r, 0.0, M_PI});
  return mounts;
}

// Range to the walls of a 12 x 9 m room from a point along a direction (no echo beyond 5 m).
double roomRange(double x, double y, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  double t = INFINITY;
  if (c > 0) t = std::min(t, (6.0 - x) / c);
  if (c < 0) t = std::min(t, (-6.0 - x) / c);
  if (s > 0) t = std::min(t, (4.5 - y) / s);
  if (s < 0) t = std::min(t, (-4.5 - y) / s);
  return t > 5.0 ? INFINITY : t;
}

struct Belt {
  fe::EnvironmentMapConfig config = fe::EnvironmentMapConfig::thesisDefaults();
  fe::EnvironmentModels models = fe::loadEnvironmentModels(fe::defaultEnvironmentModelsPath());
  const fe::SensorSettings& ring = models.sensor("sonar_ring");
  fe::SonarEvidence evidence = config.sonarEvidence(ring);
  fe::LocalMap local{kGeometry, config.localParams(models, ring)};
  fe::GlobalMap global{kGeometry, config.globalParams(models)};
  std::vector<fe::SensorPose> mounts = beltMounts();
  std::vector<fe::RangeReading> readings;
  fe::MapPatch patch;

  explicit Belt(bool max_range) {
    global.addSensor("sonar_ring");
    local.reserve(kGeometry.boxOf(-12.0, -12.0, 12.0, 12.0));
    global.reserve(kGeometry.boxOf(-12.0, -12.0, 12.0, 12.0));
    patch.message_log_ratio.reserve(300 * 300);
    // 64 robot poses along a path through the room; each sweep uses the next one.
    for (int k = 0; k < 64; ++k) {
      const double px = -4.0 + 8.0 * k / 63.0, py = 1.5 * std::sin(0.2 * k), yaw = 0.1 * k;
      for (const fe::SensorPose& m : mounts) {
        const fe::SensorPose pose{px + m.x * std::cos(yaw) - m.y * std::sin(yaw),
                                  py + m.x * std::sin(yaw) + m.y * std::cos(yaw), yaw + m.yaw};
        const double range = max_range ? INFINITY : roomRange(pose.x, pose.y, pose.yaw);
        readings.push_back(config.sonarReading(range, pose));
      }
    }
  }
};

void beltSweep(benchmark::State& state, bool fused, bool max_range) {
  Belt belt(max_range);
  const std::size_t sensors = belt.mounts.size();
  std::size_t sweep = 0, cells = 0, patch_cells = 0, messages = 0;
  auto run = [&] {
    const std::size_t first = (sweep++ % 64) * sensors;
    for (std::size_t i = 0; i < sensors; ++i)
      belt.local.assimilate(belt.evidence, belt.readings[first + i]);
    if (fused) {
      belt.local.takeChanges(belt.patch);
      belt.global.applyPatch("sonar_ring", belt.patch);
      patch_cells += belt.patch.message_log_ratio.size();
      for (float m : belt.patch.message_log_ratio) messages += !std::isnan(m);
    }
  };
  for (int i = 0; i < 128; ++i) run();  // warm-up: buffers at their final size
  const std::uint64_t cells_before = belt.evidence.counters().cells;
  const std::size_t allocations = g_allocations.load();
  patch_cells = messages = 0;
  for (auto _ : state) run();
  cells = belt.evidence.counters().cells - cells_before;
  const double iterations = static_cast<double>(state.iterations());
  state.counters["allocs_per_sweep"] = (g_allocations.load() - allocations) / iterations;
  state.counters["cells_per_sweep"] = cells / iterations;
  state.counters["sensors"] = static_cast<double>(sensors);
  if (fused) {
    state.counters["patch_cells"] = patch_cells / iterations;
    state.counters["messages"] = messages / iterations;
  }
}

void BM_BeltSweep(benchmark::State& state) { beltSweep(state, false, false); }
void BM_BeltSweepFused(benchmark::State& state) { beltSweep(state, true, false); }
void BM_BeltSweepMaxRange(benchmark::State& state) { beltSweep(state, false, true); }
void BM_BeltSweepMaxRangeFused(benchmark::State& state) { beltSweep(state, true, true); }
BENCHMARK(BM_BeltSweep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeltSweepFused)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeltSweepMaxRange)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeltSweepMaxRangeFused)->Unit(benchmark::kMicrosecond);

void BM_Memory100m(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const fe::CellBox area = kGeometry.boxOf(-50.0, -50.0, 49.99, 49.99);
    fe::LocalMap sonar(kGeometry, fe::LocalMapParams{}), vision(kGeometry, fe::LocalMapParams{});
    fe::GlobalMap global(kGeometry, fe::GlobalMapParams{});
    global.addSensor("sonar");
    global.addSensor("vision");
    sonar.reserve(area);
    vision.reserve(area);
    global.reserve(area);
    bytes = sonar.memoryBytes() + vision.memoryBytes() + global.memoryBytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["MB"] = bytes / (1024.0 * 1024.0);
}
BENCHMARK(BM_Memory100m)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
