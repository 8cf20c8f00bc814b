#include "planner_quadtree/core/search/astar.h"

#include <gtest/gtest.h>

#include <random>

namespace planner_quadtree {
namespace {

// Random geometric graph: A* and Dijkstra find the same cost on every query.
TEST(AStar, SameCostAsDijkstraOnEuclideanGraphs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec2> p(200);
  for (Vec2& v : p) v = {u(rng), u(rng)};
  WeightedGraph g(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if ((p[i] - p[j]).norm() < 1.2) g.addEdge(i, j, (p[i] - p[j]).norm());
    }
  }
  int found = 0;
  for (int q = 0; q < 50; ++q) {
    const std::size_t s = rng() % p.size(), t = rng() % p.size();
    const ShortestPath a = shortestPath(SearchAlgorithm::AStar, g, p, s, t);
    const ShortestPath d = shortestPath(SearchAlgorithm::Dijkstra, g, p, s, t);
    ASSERT_EQ(a.found, d.found);
    if (!a.found) continue;
    ++found;
    EXPECT_NEAR(a.cost, d.cost, 1e-9);
    EXPECT_EQ(a.nodes.front(), s);
    EXPECT_EQ(a.nodes.back(), t);
  }
  EXPECT_GT(found, 25);
}

TEST(AStar, ParsesTheAlgorithmName) {
  SearchAlgorithm a = SearchAlgorithm::Dijkstra;
  EXPECT_TRUE(parseSearchAlgorithm("astar", a));
  EXPECT_EQ(a, SearchAlgorithm::AStar);
  EXPECT_FALSE(parseSearchAlgorithm("bfs", a));
  EXPECT_FALSE(astar(WeightedGraph(3), {Vec2::Zero()}, 0, 2).found);  // no position for 2
}

TEST(WeightedGraph, PopNodeRemovesItsEdges) {
  WeightedGraph g(3);
  g.addEdge(0, 1, 1.0);
  const std::size_t extra = g.addNode();
  g.addEdge(extra, 0, 2.0);
  g.addEdge(2, extra, 2.0);
  g.popNode();
  EXPECT_EQ(g.size(), 3u);
  EXPECT_EQ(g.edges(0).size(), 1u);
  EXPECT_TRUE(g.edges(2).empty());
}

}  // namespace
}  // namespace planner_quadtree
