#include "planner_quadtree/core/navigation/safety_zones.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner_quadtree {

std::string validateSafetyZonesConfig(const SafetyZonesConfig& c) {
  if (!(c.safety_radius > 0.0 && std::isfinite(c.safety_radius))) {
    return "safety_radius must be > 0";
  }
  if (!(c.corridor_half_width >= 0.0 && std::isfinite(c.corridor_half_width))) {
    return "corridor_half_width must be >= 0";
  }
  return {};
}

double obstacleDistanceAlong(const Visibility& v, const std::vector<Vec2>& path, double from,
                             double horizon) {
  double along = 0.0;
  const double to = from + horizon;
  for (std::size_t i = 0; i + 1 < path.size() && along < to; ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    const double s0 = std::max(from, along), s1 = std::min(to, along + len);
    if (s1 > s0 && len > 0.0) {
      const Vec2 a = path[i] + (path[i + 1] - path[i]) * ((s0 - along) / len);
      const Vec2 b = path[i] + (path[i + 1] - path[i]) * ((s1 - along) / len);
      const double t = v.firstBlocked(a, b);
      if (t <= 1.0) return s0 - from + t * (s1 - s0);
    }
    along += len;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace planner_quadtree
