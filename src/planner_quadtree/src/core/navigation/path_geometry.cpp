#include "planner_quadtree/core/navigation/path_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner_quadtree {

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

PathProjection project(const std::vector<Vec2>& path, const Vec2& p) {
  PathProjection best;
  if (path.empty()) return best;
  best.point = path.front();
  best.distance = (p - path.front()).norm();
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const double len = d.norm();
    const double t = len > 0.0 ? std::clamp((p - path[i]).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    const Vec2 q = path[i] + d * t;
    const double dist = (p - q).norm();
    if (dist < best.distance - 1e-12) best = {i, along + t * len, dist, q};
    along += len;
  }
  return best;
}

Vec2 pointAlong(const std::vector<Vec2>& path, double along, double* heading) {
  if (path.empty()) return Vec2::Zero();
  double h = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const double len = d.norm();
    if (len > 0.0) h = std::atan2(d.y(), d.x());
    if (along <= len || i + 2 == path.size()) {
      if (heading) *heading = h;
      return len > 0.0 ? Vec2(path[i] + d * std::clamp(along / len, 0.0, 1.0)) : path[i];
    }
    along -= len;
  }
  if (heading) *heading = h;
  return path.back();
}

}  // namespace planner_quadtree
