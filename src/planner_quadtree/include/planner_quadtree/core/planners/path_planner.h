#pragma once
// The two planners together (thesis "Navegante 1", 5.3.3.4): the global planner makes the
// path; on each map change the quadtree is updated incrementally, a path still clear is kept,
// a blocked stretch inside the local window is replanned locally, and when there is no local
// path (or the path is blocked beyond the window) the global planner replans.

#include "planner_quadtree/core/planners/global_planner.h"
#include "planner_quadtree/core/planners/local_planner.h"

#include <cstdint>
#include <string>

namespace planner_quadtree {

struct PathPlannerConfig {
  GlobalPlannerConfig global;
  LocalPlannerConfig local;
};

enum class Replan : std::uint8_t { None, Local, Global, Failed };

const char* toString(Replan r);

struct ReplanResult {
  Replan action = Replan::None;
  PlanStatus status = PlanStatus::Ok;  // of the global plan when action is Global or Failed
};

class PathPlanner {
 public:
  explicit PathPlanner(const PathPlannerConfig& config = {});
  std::string setMap(const OccupancyGrid& grid);
  Plan planTo(const Vec2& robot, const Vec2& goal);
  // The map changed in `changed`; robot: the current position. Keeps the path valid.
  ReplanResult mapChanged(const OccupancyGrid& grid, const CellRect& changed, const Vec2& robot);
  const std::vector<Vec2>& path() const { return path_; }
  const GlobalPlanner& global() const { return global_; }
  GlobalPlanner& global() { return global_; }

 private:
  // The remaining path, starting at the robot's position.
  std::vector<Vec2> remaining(const Vec2& robot) const;

  PathPlannerConfig config_;
  GlobalPlanner global_;
  std::vector<Vec2> path_;
  Vec2 goal_ = Vec2::Zero();
  bool has_goal_ = false;
};

}  // namespace planner_quadtree
