#include "planner_quadtree/core/planners/path_planner.h"

#include "planner_quadtree/core/navigation/path_geometry.h"

namespace planner_quadtree {

const char* toString(Replan r) {
  switch (r) {
    case Replan::None:
      return "none";
    case Replan::Local:
      return "local";
    case Replan::Global:
      return "global";
    case Replan::Failed:
      return "failed";
  }
  return "unknown";
}

PathPlanner::PathPlanner(const PathPlannerConfig& config)
    : config_(config), global_(config.global) {}

std::string PathPlanner::setMap(const OccupancyGrid& grid) {
  std::string why = validateLocalPlannerConfig(config_.local);
  if (why.empty()) why = global_.setMap(grid);
  return why;
}

Plan PathPlanner::planTo(const Vec2& robot, const Vec2& goal) {
  Plan plan = global_.plan(robot, goal);
  has_goal_ = plan.ok();
  goal_ = goal;
  path_ = plan.path;
  return plan;
}

std::vector<Vec2> PathPlanner::remaining(const Vec2& robot) const {
  const PathProjection at = project(path_, robot);
  std::vector<Vec2> rest{robot};
  rest.insert(rest.end(), path_.begin() + static_cast<std::ptrdiff_t>(at.segment) + 1, path_.end());
  return rest;
}

ReplanResult PathPlanner::mapChanged(const OccupancyGrid& grid, const CellRect& changed,
                                     const Vec2& robot) {
  ReplanResult result;
  const std::string why = global_.updateMap(grid, changed);
  if (!why.empty()) {
    result.action = Replan::Failed;
    result.status = PlanStatus::NoMap;
    return result;
  }
  if (!has_goal_ || path_.size() < 2) return result;
  const std::vector<Vec2> rest = remaining(robot);
  const LocalRepair repair = repairPath(global_.quadtree(), config_.global.roadmap, config_.local,
                                        config_.global.search, rest);
  bool blocked_beyond = false;
  if (repair.status == RepairStatus::Clear || repair.status == RepairStatus::Repaired) {
    // The local planner sees only its window: the rest of the path is checked here.
    const Visibility v = robotVisibility(global_.quadtree(), config_.global.roadmap);
    for (std::size_t i = 1; i < repair.path.size() && !blocked_beyond; ++i) {
      blocked_beyond = !v.visible(repair.path[i - 1], repair.path[i]);
    }
    if (!blocked_beyond) {
      path_ = repair.path;
      result.action = repair.status == RepairStatus::Repaired ? Replan::Local : Replan::None;
      return result;
    }
  }
  const Plan plan = global_.plan(robot, goal_);
  result.status = plan.status;
  result.action = plan.ok() ? Replan::Global : Replan::Failed;
  path_ = plan.path;
  has_goal_ = plan.ok();
  return result;
}

}  // namespace planner_quadtree
