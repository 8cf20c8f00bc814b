#pragma once
// The global planner (thesis 5.3.3.4, "planificador Global"): the quadtree of the whole map,
// its roadmap, and the shortest path from the robot to the goal. Map changes update the
// quadtree incrementally; the roadmap is rebuilt at the next global plan.

#include "planner_quadtree/core/planners/plan.h"
#include "planner_quadtree/core/quadtree/quadtree.h"
#include "planner_quadtree/core/roadmap/roadmap.h"
#include "planner_quadtree/core/search/astar.h"

#include <string>

namespace planner_quadtree {

struct RefinementConfig {
  double path_distance = 0.5;  // m, Mixed leaves this close to the path are split
  double keep_radius = 1.0;    // m, but none this close to the robot (its path is already sent)
};

struct GlobalPlannerConfig {
  QuadtreeConfig quadtree;
  RoadmapConfig roadmap;
  SearchAlgorithm search = SearchAlgorithm::AStar;
  RefinementConfig refinement;
};

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const GlobalPlannerConfig& config = {}) : config_(config) {}
  // Empty string, or why the map or the configuration was refused (no map then).
  std::string setMap(const OccupancyGrid& grid);
  std::string updateMap(const OccupancyGrid& grid, const CellRect& changed);
  Plan plan(const Vec2& start, const Vec2& goal);
  // Start and goal checks alone (the same reasons plan() gives).
  PlanStatus check(const Vec2& start, const Vec2& goal);
  // Lazy refinement (5.3.3.1-2): splits the Mixed leaves near the path, except those near the
  // robot. Returns the number of leaves split; the next plan uses them.
  int refineAlongPath(const std::vector<Vec2>& path, const Vec2& robot);

  bool hasMap() const { return !tree_.empty(); }
  const Quadtree& quadtree() const { return tree_; }
  const Roadmap& roadmap();
  const GlobalPlannerConfig& config() const { return config_; }

 private:
  GlobalPlannerConfig config_;
  Quadtree tree_;
  Roadmap roadmap_;
  bool roadmap_stale_ = true;
};

}  // namespace planner_quadtree
