#include "planner_quadtree/core/roadmap/roadmap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../../../benchmark/reference_planners.h"
#include "planner_quadtree/core/search/astar.h"

namespace planner_quadtree {
namespace {

using test_maps::TestMap;

double planLength(const Quadtree& tree, const RoadmapConfig& config, const Vec2& a, const Vec2& b,
                  std::size_t* nodes = nullptr) {
  Roadmap r;
  r.build(tree, config);
  if (nodes) *nodes = r.nodes().size();
  const std::size_t s = r.addPoint(a), g = r.addPoint(b);
  const ShortestPath p = astar(r.graph(), r.positions(), s, g);
  return p.found ? p.cost : INFINITY;
}

constexpr double kHalf = 0.325;  // the thesis robot: 65 cm square

TEST(Roadmap, AroundASquareTheOptimumIsKnown) {
  TestMap m = test_maps::emptyMap(100, 0.1);  // 10 x 10 m
  test_maps::draw(m, {40, 40, 60, 60});       // 2 x 2 m box in the middle
  Quadtree tree;
  ASSERT_EQ(tree.build(m.grid, {}), "");
  const RoadmapConfig config;
  // Around the grown box [3.675, 6.325]^2, over its top or bottom side.
  const double side = std::hypot(3.675 - 2.0, 6.325 - 5.0);
  const double optimum = 2 * side + (6.325 - 3.675);
  EXPECT_NEAR(planLength(tree, config, {2.0, 5.0}, {8.0, 5.0}), optimum, 1e-9);
  EXPECT_NEAR(planLength(tree, config, {2.0, 6.5}, {8.0, 6.5}), 6.0, 1e-9);  // straight
}

TEST(Roadmap, ThroughADoorTheOptimumIsKnown) {
  TestMap m = test_maps::emptyMap(100, 0.1);
  test_maps::draw(m, {50, 0, 52, 60});  // wall x in [5, 5.2], door y in [6, 7]
  test_maps::draw(m, {50, 70, 52, 100});
  Quadtree tree;
  ASSERT_EQ(tree.build(m.grid, {}), "");
  const Vec2 a(2.0, 2.0), b(8.0, 2.0);
  const Vec2 p1(5.0 - kHalf, 6.0 + kHalf), p2(5.2 + kHalf, 6.0 + kHalf);
  const double optimum = (p1 - a).norm() + (p2 - p1).norm() + (b - p2).norm();
  EXPECT_NEAR(planLength(tree, {}, a, b), optimum, 1e-9);
  // A 60 cm door is narrower than the robot: no path.
  m.grid.fill({50, 66, 52, 70}, 100.0f);
  ASSERT_EQ(tree.update(m.grid, {50, 66, 52, 70}), "");
  EXPECT_TRUE(std::isinf(planLength(tree, {}, a, b)));
  // The thesis's bare-segment test lets a segment through the gap the robot cannot pass.
  RoadmapConfig bare;
  bare.footprint_visibility = false;
  EXPECT_TRUE(std::isfinite(planLength(tree, bare, a, b)));
}

TEST(Roadmap, RandomMapsMatchTheExactReferenceWithin1Percent) {
  int detours = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const TestMap m = test_maps::clutteredMap(120, 0.1, 14, seed);  // 12 x 12 m
    Quadtree tree;
    ASSERT_EQ(tree.build(m.grid, {}), "");
    const Vec2 a(1.0, 1.0), b(11.0, 11.0);
    const reference::ExactVisibility exact(m, {kHalf, kHalf});
    const double want = exact.shortest(a, b);
    const double got = planLength(tree, {}, a, b);
    ASSERT_TRUE(std::isfinite(want)) << seed << " " << got << " " << exact.vertexCount();
    EXPECT_LE(got, want * 1.01) << seed;
    EXPECT_GE(got, want - 1e-9) << seed;  // nothing beats the exact optimum
    detours += want > (b - a).norm() + 0.05;
  }
  EXPECT_GE(detours, 3);  // the maps are not trivially straight
}

TEST(Roadmap, PruningConcaveCornersLeavesTheLengthUnchanged) {
  for (std::uint64_t seed = 5; seed <= 6; ++seed) {
    TestMap m = test_maps::clutteredMap(80, 0.1, 12, seed);
    if (seed == 6) {  // a U open towards the start: concave corners inside it
      m = test_maps::emptyMap(80, 0.1);
      test_maps::draw(m, {30, 30, 50, 34});
      test_maps::draw(m, {46, 34, 50, 50});
      test_maps::draw(m, {30, 46, 46, 50});
    }
    Quadtree tree;
    ASSERT_EQ(tree.build(m.grid, {}), "");
    RoadmapConfig all;
    all.prune_concave = false;
    all.tangent_edges_only = false;
    std::size_t pruned_nodes = 0, all_nodes = 0;
    const Vec2 a(1.0, 1.0), b(7.0, 7.0);
    const double pruned = planLength(tree, {}, a, b, &pruned_nodes);
    const double unpruned = planLength(tree, all, a, b, &all_nodes);
    ASSERT_TRUE(std::isfinite(pruned));
    EXPECT_NEAR(pruned, unpruned, 1e-9) << seed;
    EXPECT_GT(pruned, (b - a).norm() + 0.01) << seed;
    EXPECT_LT(pruned_nodes, all_nodes);
  }
}

TEST(Roadmap, WindowKeepsOnlyItsNodesAndAddedPointsGo) {
  const TestMap m = test_maps::clutteredMap(120, 0.1, 30, 3);
  Quadtree tree;
  ASSERT_EQ(tree.build(m.grid, {}), "");
  Roadmap r;
  r.build(tree, {}, CellRect{30, 30, 55, 55});
  for (const Vec2& p : r.positions()) {
    EXPECT_GE(p.x(), 3.0);
    EXPECT_LE(p.y(), 5.5);
  }
  const std::size_t nodes = r.nodes().size(), edges = r.edgeCount();
  r.addPoint({4.0, 4.0});
  r.removeAddedPoints();
  EXPECT_EQ(r.nodes().size(), nodes);
  EXPECT_EQ(r.edgeCount(), edges);
}

TEST(Roadmap, MixedLeavesAreObstaclesAndRefinementShortensThePath) {
  TestMap m = test_maps::emptyMap(128, 0.1);
  test_maps::draw(m, {61, 40, 63, 90});  // a thin wall inside coarse Mixed cells
  Quadtree tree;
  QuadtreeConfig coarse;
  coarse.min_cell_size = 0.8;
  ASSERT_EQ(tree.build(m.grid, coarse), "");
  const Vec2 a(3.0, 6.5), b(9.5, 6.5);
  const double before = planLength(tree, {}, a, b);
  tree.refine({48, 32, 80, 100});
  const double after = planLength(tree, {}, a, b);
  Quadtree fine;
  ASSERT_EQ(fine.build(m.grid, {}), "");
  EXPECT_GT(before, after + 0.05);
  EXPECT_NEAR(after, planLength(fine, {}, a, b), 1e-9);
}

}  // namespace
}  // namespace planner_quadtree
