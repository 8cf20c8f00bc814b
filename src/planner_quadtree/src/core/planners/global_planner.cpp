#include "planner_quadtree/core/planners/global_planner.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {

std::string GlobalPlanner::setMap(const OccupancyGrid& grid) {
  std::string why = validateRoadmapConfig(config_.roadmap);
  if (why.empty()) why = tree_.build(grid, config_.quadtree);
  roadmap_stale_ = true;
  return why;
}

std::string GlobalPlanner::updateMap(const OccupancyGrid& grid, const CellRect& changed) {
  const std::string why = tree_.update(grid, changed);
  if (why.empty()) roadmap_stale_ = true;
  return why;
}

const Roadmap& GlobalPlanner::roadmap() {
  if (roadmap_stale_ && hasMap()) {
    roadmap_.build(tree_, config_.roadmap);
    roadmap_stale_ = false;
  }
  return roadmap_;
}

PlanStatus GlobalPlanner::check(const Vec2& start, const Vec2& goal) {
  if (!hasMap()) return PlanStatus::NoMap;
  if (!start.allFinite() || !goal.allFinite()) return PlanStatus::InvalidPoint;
  const OccupancyGrid& g = tree_.gridGeometry();
  if (!g.containsPoint(start)) return PlanStatus::StartOutsideMap;
  if (!g.containsPoint(goal)) return PlanStatus::GoalOutsideMap;
  // A plain walk: refusing a bad goal must not wait for a roadmap rebuild.
  const Visibility v = robotVisibility(tree_, config_.roadmap);
  if (!v.footprintFree(start)) return PlanStatus::StartInObstacle;
  if (!v.footprintFree(goal)) return PlanStatus::GoalInObstacle;
  return PlanStatus::Ok;
}

Plan GlobalPlanner::plan(const Vec2& start, const Vec2& goal) {
  Plan result;
  result.status = check(start, goal);
  if (!result.ok()) return result;
  roadmap();
  const std::size_t s = roadmap_.addPoint(start), t = roadmap_.addPoint(goal);
  const ShortestPath sp =
      shortestPath(config_.search, roadmap_.graph(), roadmap_.positions(), s, t);
  if (sp.found) {
    for (std::size_t n : sp.nodes) result.path.push_back(roadmap_.positions()[n]);
    result.length = sp.cost;
  } else {
    result.status = PlanStatus::Unreachable;
  }
  roadmap_.removeAddedPoints();
  return result;
}

int GlobalPlanner::refineAlongPath(const std::vector<Vec2>& path, const Vec2& robot) {
  if (!hasMap() || path.size() < 2) return 0;
  const double res = tree_.resolution();
  const Vec2 o = tree_.origin();
  const double reach = config_.refinement.path_distance;
  const double keep = config_.refinement.keep_radius;
  int split = 0;
  // Each path stretch beyond the keep radius, cut into pieces of about a cell of the plain
  // tree, refines the box around the piece.
  const double piece = std::max(config_.quadtree.min_cell_size, res);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / piece)));
    for (int k = 0; k < n; ++k) {
      const Vec2 p = a + d * ((k + 0.5) / n);
      if ((p - robot).norm() <= keep + (reach + piece / 2) * std::sqrt(2.0)) continue;
      const Vec2 lo = (p - o).array() / res - (reach + piece / 2) / res;
      const Vec2 hi = (p - o).array() / res + (reach + piece / 2) / res;
      split +=
          tree_.refine({static_cast<int>(std::floor(lo.x())), static_cast<int>(std::floor(lo.y())),
                        static_cast<int>(std::ceil(hi.x())), static_cast<int>(std::ceil(hi.y()))});
    }
  }
  if (split > 0) roadmap_stale_ = true;
  return split;
}

}  // namespace planner_quadtree
