#include "planner_quadtree/core/search/dijkstra.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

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

ShortestPath dijkstra(const WeightedGraph& graph, std::size_t source, std::size_t target) {
  ShortestPath result;
  if (source >= graph.size() || target >= graph.size()) {
    return result;
  }
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> distance(graph.size(), kInfinity);
  std::vector<std::size_t> previous(graph.size(), kNone);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  distance[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (d > distance[node]) {
      continue;  // stale queue entry
    }
    if (node == target) {
      break;
    }
    for (const WeightedEdge& e : graph.edges(node)) {
      const double candidate = d + e.cost;
      if (candidate < distance[e.to]) {
        distance[e.to] = candidate;
        previous[e.to] = node;
        open.push({candidate, e.to});
      }
    }
  }
  if (distance[target] == kInfinity) {
    return result;
  }
  result.found = true;
  result.cost = distance[target];
  for (std::size_t n = target; n != kNone; n = previous[n]) {
    result.nodes.push_back(n);
  }
  std::reverse(result.nodes.begin(), result.nodes.end());
  return result;
}

}  // namespace planner_quadtree
