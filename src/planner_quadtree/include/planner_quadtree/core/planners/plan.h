#pragma once
// A planner's answer: the path, or why there is none (a bad goal gets a reason, never a crash).

#include "planner_quadtree/core/map/occupancy_grid.h"

#include <cstdint>
#include <string>
#include <vector>

namespace planner_quadtree {

enum class PlanStatus : std::uint8_t {
  Ok,
  NoMap,         // no valid map yet
  InvalidPoint,  // NaN or infinite coordinates
  StartOutsideMap,
  GoalOutsideMap,
  StartInObstacle,  // the robot's footprint there overlaps a Full or Mixed cell or the map edge
  GoalInObstacle,
  Unreachable,  // both free, but no collision-free path joins them
};

const char* toString(PlanStatus s);

struct Plan {
  PlanStatus status = PlanStatus::NoMap;
  std::vector<Vec2> path;  // start first, goal last (map frame, m)
  double length = 0.0;     // m
  bool ok() const { return status == PlanStatus::Ok; }
};

double pathLength(const std::vector<Vec2>& path);

}  // namespace planner_quadtree
