#pragma once
// Dijkstra's shortest path over the roadmap (thesis 5.3.3.2). The roadmap's nodes are the
// corners of free quadtree cells; its edges join mutually visible corners, weighted by length.

#include <cstddef>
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

}  // namespace planner_quadtree
