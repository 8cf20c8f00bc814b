#include "planner_quadtree/core/planners/plan.h"

namespace planner_quadtree {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok:
      return "ok";
    case PlanStatus::NoMap:
      return "no map";
    case PlanStatus::InvalidPoint:
      return "start or goal is not a finite point";
    case PlanStatus::StartOutsideMap:
      return "start outside the map";
    case PlanStatus::GoalOutsideMap:
      return "goal outside the map";
    case PlanStatus::StartInObstacle:
      return "start inside an obstacle (the robot's footprint overlaps an occupied cell)";
    case PlanStatus::GoalInObstacle:
      return "goal inside an obstacle (the robot's footprint overlaps an occupied cell)";
    case PlanStatus::Unreachable:
      return "goal unreachable";
  }
  return "unknown status";
}

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace planner_quadtree
