#include "planner_quadtree/core/search/dijkstra.h"

#include <gtest/gtest.h>

#include <limits>

namespace planner_quadtree {
namespace {

TEST(Dijkstra, PrefersTheCheaperDetour) {
  WeightedGraph g(4);
  ASSERT_TRUE(g.addEdge(0, 1, 1.0));
  ASSERT_TRUE(g.addEdge(1, 3, 1.0));
  ASSERT_TRUE(g.addEdge(0, 2, 0.5));
  ASSERT_TRUE(g.addEdge(2, 3, 2.0));
  ASSERT_TRUE(g.addEdge(0, 3, 5.0));
  const auto path = dijkstra(g, 0, 3);
  ASSERT_TRUE(path.found);
  EXPECT_DOUBLE_EQ(path.cost, 2.0);
  EXPECT_EQ(path.nodes, (std::vector<std::size_t>{0, 1, 3}));
}

TEST(Dijkstra, UnreachableTargetIsReported) {
  WeightedGraph g(3);
  g.addEdge(0, 1, 1.0);
  EXPECT_FALSE(dijkstra(g, 0, 2).found);
  EXPECT_FALSE(dijkstra(g, 0, 7).found);
}

TEST(Dijkstra, SourceEqualsTarget) {
  WeightedGraph g(2);
  const auto path = dijkstra(g, 1, 1);
  ASSERT_TRUE(path.found);
  EXPECT_DOUBLE_EQ(path.cost, 0.0);
  EXPECT_EQ(path.nodes, (std::vector<std::size_t>{1}));
}

TEST(WeightedGraph, RejectsInvalidEdges) {
  WeightedGraph g(2);
  EXPECT_FALSE(g.addEdge(0, 5, 1.0));
  EXPECT_FALSE(g.addEdge(0, 1, -1.0));
  EXPECT_FALSE(g.addEdge(0, 1, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(g.edges(0).empty());
}

TEST(Dijkstra, GridShortestPathLength) {
  // 10x10 grid with unit edges: the corner-to-corner path costs 18 and visits 19 nodes.
  constexpr std::size_t n = 10;
  WeightedGraph g(n * n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      if (c + 1 < n) g.addEdge(r * n + c, r * n + c + 1, 1.0);
      if (r + 1 < n) g.addEdge(r * n + c, (r + 1) * n + c, 1.0);
    }
  }
  const auto path = dijkstra(g, 0, n * n - 1);
  ASSERT_TRUE(path.found);
  EXPECT_DOUBLE_EQ(path.cost, 18.0);
  EXPECT_EQ(path.nodes.size(), 19u);
}

}  // namespace
}  // namespace planner_quadtree
