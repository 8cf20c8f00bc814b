#pragma once
// Dijkstra's shortest path over the roadmap (thesis 5.3.3.2). The roadmap's nodes are the
// corners of free quadtree cells; its edges join mutually visible corners, weighted by length.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace planner_quadtree {

struct WeightedEdge {
  std::size_t to = 0;
  double cost = 0.0;  // non-negative
};

class WeightedGraph {
 public:
  explicit WeightedGraph(std::size_t nodes = 0) : adjacency_(nodes) {}
  std::size_t addNode();
  // Adds an undirected edge. Returns false (and adds nothing) for unknown nodes or a cost
  // that is negative or not finite, which would break Dijkstra's invariant.
  bool addEdge(std::size_t a, std::size_t b, double cost);
  // Removes the last node and its edges (the start and goal of one query).
  void popNode();
  std::size_t size() const { return adjacency_.size(); }
  const std::vector<WeightedEdge>& edges(std::size_t node) const { return adjacency_[node]; }

 private:
  std::vector<std::vector<WeightedEdge>> adjacency_;
};

struct ShortestPath {
  bool found = false;
  double cost = 0.0;
  std::vector<std::size_t> nodes;  // source first, target last
};

ShortestPath dijkstra(const WeightedGraph& graph, std::size_t source, std::size_t target);

// Best-first search shared by Dijkstra (heuristic 0) and A*: heuristic(node) must not
// overestimate the remaining cost.
template <class Heuristic>
ShortestPath bestFirst(const WeightedGraph& graph, std::size_t source, std::size_t target,
                       Heuristic&& heuristic);

template <class Heuristic>
ShortestPath bestFirst(const WeightedGraph& graph, std::size_t source, std::size_t target,
                       Heuristic&& heuristic) {
  ShortestPath result;
  if (source >= graph.size() || target >= graph.size()) return result;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> distance(graph.size(), kInfinity);
  std::vector<std::size_t> previous(graph.size(), kNone);
  using Entry = std::pair<double, std::size_t>;  // (distance + heuristic, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  distance[source] = 0.0;
  open.push({heuristic(source), source});
  while (!open.empty()) {
    const auto [f, node] = open.top();
    open.pop();
    const double d = distance[node];
    if (f > d + heuristic(node)) continue;  // stale queue entry
    if (node == target) break;
    for (const WeightedEdge& e : graph.edges(node)) {
      const double candidate = d + e.cost;
      if (candidate < distance[e.to]) {
        distance[e.to] = candidate;
        previous[e.to] = node;
        open.push({candidate + heuristic(e.to), e.to});
      }
    }
  }
  if (distance[target] == kInfinity) return result;
  result.found = true;
  result.cost = distance[target];
  for (std::size_t n = target; n != kNone; n = previous[n]) result.nodes.push_back(n);
  std::reverse(result.nodes.begin(), result.nodes.end());
  return result;
}

}  // namespace planner_quadtree
