#include "planner_quadtree/core/search/astar.h"

namespace planner_quadtree {

bool parseSearchAlgorithm(const std::string& name, SearchAlgorithm& out) {
  if (name == "dijkstra") {
    out = SearchAlgorithm::Dijkstra;
  } else if (name == "astar") {
    out = SearchAlgorithm::AStar;
  } else {
    return false;
  }
  return true;
}

ShortestPath astar(const WeightedGraph& graph, const std::vector<Vec2>& positions,
                   std::size_t source, std::size_t target) {
  if (target >= positions.size() || positions.size() < graph.size()) return {};
  const Vec2 goal = positions[target];
  return bestFirst(graph, source, target,
                   [&](std::size_t n) { return (positions[n] - goal).norm(); });
}

ShortestPath shortestPath(SearchAlgorithm algorithm, const WeightedGraph& graph,
                          const std::vector<Vec2>& positions, std::size_t source,
                          std::size_t target) {
  return algorithm == SearchAlgorithm::AStar ? astar(graph, positions, source, target)
                                             : dijkstra(graph, source, target);
}

}  // namespace planner_quadtree
