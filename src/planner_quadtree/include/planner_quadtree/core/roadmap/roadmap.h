#pragma once
// The roadmap of thesis 5.3.3.2: a visibility graph whose nodes are the convex corners of the
// Full and Mixed quadtree cells, each pushed outward by half the robot's size (eq. 5.8), plus
// the start and the goal; an edge of Euclidean length joins two nodes that see each other
// (eq. 5.9). Concave corners are pruned (a shortest path never bends at one), and so are edges
// that are not tangent to the obstacle at both corner ends (nor can they be on a shortest path).
// Map frame: Y up, so sentidoY of eq. 5.8 is flipped with respect to the thesis's screen.

#include "planner_quadtree/core/quadtree/quadtree.h"
#include "planner_quadtree/core/roadmap/visibility.h"
#include "planner_quadtree/core/search/dijkstra.h"

#include <optional>
#include <string>
#include <vector>

namespace planner_quadtree {

struct RoadmapConfig {
  double robot_size_x = 0.65;  // m, X_robot of eq. 5.8 (the thesis robot: 65 x 65 cm)
  double robot_size_y = 0.65;  // m, Y_robot
  bool prune_concave = true;   // keep only convex corners (false: every corner, for tests)
  bool tangent_edges_only = true;
  bool footprint_visibility = true;  // see visibility.h
};

std::string validateRoadmapConfig(const RoadmapConfig& c);

// The visibility test of the robot the configuration describes.
inline Visibility robotVisibility(const Quadtree& tree, const RoadmapConfig& c) {
  return Visibility(tree, Vec2(c.robot_size_x, c.robot_size_y) / 2.0, c.footprint_visibility);
}

struct RoadmapNode {
  Vec2 position;  // map frame, m
  int sx = 0;     // away from the obstacle along x (+1, -1; 0 for an added point)
  int sy = 0;
};

class Roadmap {
 public:
  // window (cells): only nodes inside it (the local planner's window); none: the whole map.
  void build(const Quadtree& tree, const RoadmapConfig& config,
             const std::optional<CellRect>& window = std::nullopt);
  // Adds a free point (start, goal) joined to every node it sees; returns its index.
  std::size_t addPoint(const Vec2& p);
  // Removes the points added since build().
  void removeAddedPoints();

  const std::vector<RoadmapNode>& nodes() const { return nodes_; }
  const std::vector<Vec2>& positions() const { return positions_; }
  const WeightedGraph& graph() const { return graph_; }
  std::size_t cornerCount() const { return corners_; }
  std::size_t edgeCount() const { return edges_; }
  const Visibility& visibility() const { return *visibility_; }
  bool built() const { return visibility_.has_value(); }

 private:
  void collectCorners(const Quadtree& tree, const CellRect& leaves, const CellRect& window);
  bool tangent(const RoadmapNode& n, const Vec2& d) const;
  void connect(std::size_t i, std::size_t j);

  RoadmapConfig config_;
  std::optional<Visibility> visibility_;
  std::vector<RoadmapNode> nodes_;
  std::vector<Vec2> positions_;
  WeightedGraph graph_;
  std::size_t corners_ = 0;
  std::size_t edges_ = 0;
};

}  // namespace planner_quadtree
