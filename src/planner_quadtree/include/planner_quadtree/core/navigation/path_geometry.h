#pragma once
// Poses and polyline paths: projection of the robot onto the path and points along it.

#include "planner_quadtree/core/map/occupancy_grid.h"

#include <vector>

namespace planner_quadtree {

struct Pose2 {
  double x = 0.0, y = 0.0, theta = 0.0;  // m, m, rad (map frame, REP-103)
  Vec2 position() const { return {x, y}; }
};

double wrapAngle(double a);  // to (-pi, pi]

struct PathProjection {
  std::size_t segment = 0;  // path[segment] -> path[segment + 1]
  double along = 0.0;       // m of path from path[0] to the projection
  double distance = 0.0;    // m from the point to the path
  Vec2 point = Vec2::Zero();
};

// The closest point of the path (a single point is a path of length 0).
PathProjection project(const std::vector<Vec2>& path, const Vec2& p);
// The point `along` m from path[0] (clamped to the ends), and the heading of its segment.
Vec2 pointAlong(const std::vector<Vec2>& path, double along, double* heading = nullptr);

}  // namespace planner_quadtree
