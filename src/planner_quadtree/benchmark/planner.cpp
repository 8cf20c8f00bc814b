// Cost and path quality of the quadtree planner (thesis 5.3.3) on one core, on 50 x 50 m maps
// at 10 cm (cluttered: 300 boxes; office: rooms, walls with doors, desks), each generated
// deterministically (test_maps.h), against two references computed in the same run
// (reference_planners.h):
//   grid A*   8-connected A* on the cell grid inflated by the robot's footprint;
//   exact     the visibility graph over every obstacle vertex (eq. 5.8 offsets), each edge
//             tested against every grown rectangle: the exact shortest path.
//   Global/<map>         per iteration: grid A* (inflation + search), and quadtree build,
//                        roadmap build and one query. Counters in ms and m, and the ratios
//                        query_speedup = grid search / query (target >= 5),
//                        total_speedup = grid (inflation + search) / (tree + roadmap + query)
//                        (target >= 1), vs_exact_pct (target <= 1 %), vs_grid_pct (< 0).
//   LocalReplan/<map>    a 40 x 40 cm obstacle appears on the path 0.6-1 m ahead; the local
//                        planner replans in the 2.5 m window. Target <= 2 ms.
//   IncrementalUpdate    100 changed cells (a 10 x 10 block, or 100 scattered cells, one
//                        update each) into the quadtree. Target <= 1 ms.
//
//   taskset -c 1 planner_quadtree_bench_planner
#include "planner_quadtree/core/navigation/path_geometry.h"
#include "planner_quadtree/core/planners/path_planner.h"

#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <map>
#include <string>

#include "reference_planners.h"
#include "test_maps.h"

namespace pq = planner_quadtree;

namespace {

const pq::Vec2 kStart(1.55, 1.55), kGoal(48.45, 48.45);  // cell centres (for grid A*)
const pq::Vec2 kHalf(0.325, 0.325);                      // the thesis robot, 65 x 65 cm

const pq::test_maps::TestMap& benchMap(int which) {
  static const pq::test_maps::TestMap cluttered = pq::test_maps::clutteredMap(500, 0.1, 300, 1);
  static const pq::test_maps::TestMap office = pq::test_maps::officeMap(500, 0.1, 2);
  return which == 0 ? cluttered : office;
}

// Thread CPU time: the figures do not depend on what else runs on a shared machine.
double cpuNow() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// The exact optimum, once per map (it takes about half a second).
double exactLength(int which) {
  static std::map<int, double> cache;
  if (!cache.count(which)) {
    cache[which] = pq::reference::ExactVisibility(benchMap(which), kHalf).shortest(kStart, kGoal);
  }
  return cache[which];
}

void BM_Global(benchmark::State& state, int which) {
  const pq::test_maps::TestMap& m = benchMap(which);
  const double exact = exactLength(which);
  constexpr int kQueries = 20;
  double inflate_s = 0, search_s = 0, tree_s = 0, roadmap_s = 0, query_s = 0;
  double grid_length = 0, length = 0;
  std::size_t nodes = 0, edges = 0, leaves = 0;
  for (auto _ : state) {
    const double t0 = cpuNow();
    pq::reference::GridAStar grid;
    grid.inflate(m.grid, kHalf);
    const double t1 = cpuNow();
    grid_length = grid.shortest(kStart, kGoal);
    const double t2 = cpuNow();
    pq::Quadtree tree;
    tree.build(m.grid, {});
    const double t3 = cpuNow();
    pq::Roadmap roadmap;
    roadmap.build(tree, {});
    const double t4 = cpuNow();
    for (int q = 0; q < kQueries; ++q) {
      const std::size_t s = roadmap.addPoint(kStart), g = roadmap.addPoint(kGoal);
      const pq::ShortestPath p = pq::astar(roadmap.graph(), roadmap.positions(), s, g);
      length = p.found ? p.cost : INFINITY;
      roadmap.removeAddedPoints();
    }
    const double t5 = cpuNow();
    inflate_s += t1 - t0;
    search_s += t2 - t1;
    tree_s += t3 - t2;
    roadmap_s += t4 - t3;
    query_s += (t5 - t4) / kQueries;
    nodes = roadmap.nodes().size();
    edges = roadmap.edgeCount();
    leaves = tree.leafCount();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["grid_inflate_ms"] = 1e3 * inflate_s / n;
  state.counters["grid_search_ms"] = 1e3 * search_s / n;
  state.counters["tree_ms"] = 1e3 * tree_s / n;
  state.counters["roadmap_ms"] = 1e3 * roadmap_s / n;
  state.counters["query_ms"] = 1e3 * query_s / n;
  state.counters["query_speedup"] = search_s / query_s;
  state.counters["total_speedup"] = (inflate_s + search_s) / (tree_s + roadmap_s + query_s);
  state.counters["length_m"] = length;
  state.counters["exact_m"] = exact;
  state.counters["grid_m"] = grid_length;
  state.counters["vs_exact_pct"] = 100.0 * (length / exact - 1.0);
  state.counters["vs_grid_pct"] = 100.0 * (length / grid_length - 1.0);
  state.counters["leaves"] = static_cast<double>(leaves);
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["edges"] = static_cast<double>(edges);
}
BENCHMARK_CAPTURE(BM_Global, cluttered, 0)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Global, office, 1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LocalReplan(benchmark::State& state, int which) {
  pq::test_maps::TestMap m = benchMap(which);
  pq::PathPlanner planner;
  planner.setMap(m.grid);
  const pq::Plan plan = planner.planTo(kStart, kGoal);
  const pq::RoadmapConfig roadmap;
  const pq::LocalPlannerConfig local;
  // Robot positions along the path with a box 0.5-1 m ahead of them; keep those the local
  // planner can go around (the others need the global planner).
  std::vector<std::vector<pq::Vec2>> cases;
  pq::Quadtree tree = planner.global().quadtree();
  for (double s = 3.0; s < plan.length - 3.0 && cases.size() < 8; s += 2.7) {
    double heading = 0.0;
    const pq::Vec2 robot = pq::pointAlong(plan.path, s, &heading);
    const pq::Vec2 box = pq::pointAlong(plan.path, s + 0.6 + 0.1 * (cases.size() % 5));
    const int cx = static_cast<int>(std::floor(box.x() / 0.1)),
              cy = static_cast<int>(std::floor(box.y() / 0.1));
    const pq::CellRect r{cx - 2, cy - 2, cx + 2, cy + 2};
    pq::OccupancyGrid g = m.grid;
    g.fill(r, 100.0f);
    pq::Quadtree changed = tree;
    changed.update(g, r);
    const pq::PathProjection at = pq::project(plan.path, robot);
    std::vector<pq::Vec2> rest{robot};
    rest.insert(rest.end(), plan.path.begin() + at.segment + 1, plan.path.end());
    const pq::LocalRepair repair =
        pq::repairPath(changed, roadmap, local, pq::SearchAlgorithm::AStar, rest);
    if (repair.status == pq::RepairStatus::Repaired) {
      cases.push_back(rest);
      tree = changed;  // the boxes stay: each case sees the earlier ones too
    }
  }
  if (cases.empty()) {
    state.SkipWithError("no case the local planner can repair");
    return;
  }
  std::size_t i = 0, repaired = 0;
  for (auto _ : state) {
    const pq::LocalRepair repair =
        pq::repairPath(tree, roadmap, local, pq::SearchAlgorithm::AStar, cases[i++ % cases.size()]);
    repaired += repair.status == pq::RepairStatus::Repaired;
    benchmark::DoNotOptimize(repair);
  }
  state.counters["cases"] = static_cast<double>(cases.size());
  state.counters["repaired_pct"] = 100.0 * repaired / state.iterations();
}
BENCHMARK_CAPTURE(BM_LocalReplan, cluttered, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalReplan, office, 1)->Unit(benchmark::kMillisecond);

void incremental(benchmark::State& state, bool scattered) {
  pq::test_maps::TestMap m = benchMap(0);
  pq::Quadtree tree;
  tree.build(m.grid, {});
  pq::test_maps::Lcg rng(3);
  std::vector<pq::CellRect> cells;
  for (int k = 0; k < 100; ++k) {
    const int x = rng.uniform(100, 399), y = rng.uniform(100, 399);
    cells.push_back({x, y, x + 1, y + 1});
  }
  float value = 100.0f;
  for (auto _ : state) {
    value = 100.0f - value;  // alternate, so that every update changes the cells
    if (scattered) {
      for (const pq::CellRect& c : cells) {
        m.grid.at(c.x0, c.y0) = value;
        tree.update(m.grid, c);
      }
    } else {
      const pq::CellRect block{240, 240, 250, 250};
      m.grid.fill(block, value);
      tree.update(m.grid, block);
    }
    benchmark::ClobberMemory();
  }
  state.counters["cells"] = 100;
}
void BM_IncrementalUpdateBlock(benchmark::State& state) { incremental(state, false); }
void BM_IncrementalUpdateScattered(benchmark::State& state) { incremental(state, true); }
BENCHMARK(BM_IncrementalUpdateBlock)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IncrementalUpdateScattered)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
