#include "planner_quadtree/core/roadmap/roadmap.h"

#include <cmath>

namespace planner_quadtree {

std::string validateRoadmapConfig(const RoadmapConfig& c) {
  if (!(c.robot_size_x >= 0.0 && c.robot_size_y >= 0.0 && std::isfinite(c.robot_size_x) &&
        std::isfinite(c.robot_size_y))) {
    return "robot size must be a non-negative number";
  }
  return {};
}

void Roadmap::build(const Quadtree& tree, const RoadmapConfig& config,
                    const std::optional<CellRect>& window) {
  config_ = config;
  const Vec2 half(config.robot_size_x / 2.0, config.robot_size_y / 2.0);
  visibility_.emplace(tree, half, config.footprint_visibility);
  if (!window) visibility_->prepareCellStates();  // many queries over the whole map
  nodes_.clear();
  positions_.clear();
  corners_ = edges_ = 0;
  const OccupancyGrid& g = tree.gridGeometry();
  const CellRect map = g.bounds();
  const CellRect w = window ? window->intersection(map) : map;
  // Corners whose offset node can fall in the window.
  const int margin = static_cast<int>(std::ceil(half.maxCoeff() / g.resolution)) + 1;
  const CellRect leaves{w.x0 - margin, w.y0 - margin, w.x1 + margin, w.y1 + margin};
  collectCorners(tree, leaves.intersection(map), w);
  graph_ = WeightedGraph(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) connect(i, j);
  }
}

void Roadmap::collectCorners(const Quadtree& tree, const CellRect& leaves, const CellRect& window) {
  const OccupancyGrid& g = tree.gridGeometry();
  const Vec2 half = visibility_->halfSize();
  const Vec2 wmin = g.toWorld(window.x0, window.y0), wmax = g.toWorld(window.x1, window.y1);
  tree.forEachLeafIn(leaves, [&](const QuadtreeNode& leaf) {
    if (!isBlocked(leaf.label)) return;
    for (int k = 0; k < 4; ++k) {
      const int dx = k % 2, dy = k / 2;  // which corner of the leaf
      const int cx = leaf.x + dx * leaf.size(), cy = leaf.y + dy * leaf.size();
      const int sx = dx ? 1 : -1, sy = dy ? 1 : -1;  // away from the leaf
      if (config_.prune_concave) {
        // Convex corner of the obstacle union: the leaf's quadrant is the only blocked one.
        const int ox = cx + (sx > 0 ? 0 : -1), oy = cy + (sy > 0 ? 0 : -1);  // opposite cell
        if (tree.blockedAt(ox, oy) || tree.blockedAt(ox - sx, oy) || tree.blockedAt(ox, oy - sy)) {
          continue;
        }
      }
      ++corners_;
      const Vec2 p = tree.cornerOf(cx, cy) + Vec2(sx * half.x(), sy * half.y());  // eq. 5.8
      if (p.x() < wmin.x() || p.y() < wmin.y() || p.x() > wmax.x() || p.y() > wmax.y()) continue;
      if (!visibility_->footprintFree(p)) continue;
      nodes_.push_back({p, sx, sy});
      positions_.push_back(p);
    }
  });
}

bool Roadmap::tangent(const RoadmapNode& n, const Vec2& d) const {
  // The line through the corner keeps the obstacle's quadrant on one side.
  return !config_.tangent_edges_only || (d.x() * n.sx) * (d.y() * n.sy) <= 0.0;
}

void Roadmap::connect(std::size_t i, std::size_t j) {
  const Vec2 d = positions_[j] - positions_[i];
  if (!tangent(nodes_[i], d) || !tangent(nodes_[j], d)) return;
  if (!visibility_->visible(positions_[i], positions_[j])) return;
  graph_.addEdge(i, j, d.norm());
  ++edges_;
}

std::size_t Roadmap::addPoint(const Vec2& p) {
  const std::size_t index = graph_.addNode();
  nodes_.push_back({p, 0, 0});
  positions_.push_back(p);
  for (std::size_t j = 0; j < index; ++j) connect(j, index);
  return index;
}

void Roadmap::removeAddedPoints() {
  while (!nodes_.empty() && nodes_.back().sx == 0) {
    for (const WeightedEdge& e : graph_.edges(nodes_.size() - 1)) {
      if (e.to != nodes_.size() - 1) --edges_;
    }
    graph_.popNode();
    nodes_.pop_back();
    positions_.pop_back();
  }
}

}  // namespace planner_quadtree
