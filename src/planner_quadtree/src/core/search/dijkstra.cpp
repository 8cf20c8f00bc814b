#include "planner_quadtree/core/search/dijkstra.h"

#include <cmath>
#include <cstddef>

namespace planner_quadtree {

std::size_t WeightedGraph::addNode() {
  adjacency_.emplace_back();
  return adjacency_.size() - 1;
}

bool WeightedGraph::addEdge(std::size_t a, std::size_t b, double cost) {
  if (a >= adjacency_.size() || b >= adjacency_.size() || !std::isfinite(cost) || cost < 0.0) {
    return false;
  }
  adjacency_[a].push_back({b, cost});
  adjacency_[b].push_back({a, cost});
  return true;
}

void WeightedGraph::popNode() {
  if (adjacency_.empty()) return;
  const std::size_t last = adjacency_.size() - 1;
  for (const WeightedEdge& e : adjacency_[last]) {
    if (e.to == last) continue;
    std::vector<WeightedEdge>& other = adjacency_[e.to];
    // The edge to the last node was added last, so it is near the back.
    for (std::size_t k = other.size(); k-- > 0;) {
      if (other[k].to == last) {
        other.erase(other.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
    }
  }
  adjacency_.pop_back();
}

ShortestPath dijkstra(const WeightedGraph& graph, std::size_t source, std::size_t target) {
  return bestFirst(graph, source, target, [](std::size_t) { return 0.0; });
}

}  // namespace planner_quadtree
