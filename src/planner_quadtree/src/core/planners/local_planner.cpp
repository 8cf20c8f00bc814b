#include "planner_quadtree/core/planners/local_planner.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {
namespace {

struct Window {
  Vec2 lo, hi;
  bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y();
  }
  // The part [t0, t1] of a-b inside the window; false if none.
  bool clip(const Vec2& a, const Vec2& b, double& t0, double& t1) const {
    t0 = 0.0;
    t1 = 1.0;
    const Vec2 d = b - a;
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (a[k] < lo[k] || a[k] > hi[k]) return false;
        continue;
      }
      double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1;
  }
};

// First blocked point of the path inside the window: segment index and the point.
bool firstBlocked(const Visibility& v, const Window& w, const std::vector<Vec2>& path,
                  std::size_t& segment, Vec2& point) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    double t0, t1;
    if (!w.clip(path[k], path[k + 1], t0, t1)) continue;
    const Vec2 a = path[k] + (path[k + 1] - path[k]) * t0;
    const Vec2 b = path[k] + (path[k + 1] - path[k]) * t1;
    const double t = v.firstBlocked(a, b);
    if (t <= 1.0) {
      segment = k;
      point = a + (b - a) * t;
      return true;
    }
  }
  return false;
}

}  // namespace

std::string validateLocalPlannerConfig(const LocalPlannerConfig& c) {
  if (!(c.window_size > 0.0 && std::isfinite(c.window_size))) return "window_size must be > 0";
  if (!(c.safety_radius >= 0.0 && c.safety_radius < c.window_size / 2)) {
    return "safety_radius must be in [0, window_size / 2)";
  }
  return {};
}

const char* toString(RepairStatus s) {
  switch (s) {
    case RepairStatus::Clear:
      return "clear";
    case RepairStatus::Repaired:
      return "repaired";
    case RepairStatus::NoLocalPath:
      return "no local path";
    case RepairStatus::Invalid:
      return "invalid input";
  }
  return "unknown status";
}

LocalRepair repairPath(const Quadtree& tree, const RoadmapConfig& roadmap_config,
                       const LocalPlannerConfig& config, SearchAlgorithm search,
                       const std::vector<Vec2>& input) {
  LocalRepair out;
  if (tree.empty() || input.size() < 2 || !validateLocalPlannerConfig(config).empty()) {
    return out;
  }
  out.path = input;
  out.first_kept = input.size() - 1;
  const double res = tree.resolution();
  const Vec2 robot = input.front(), o = tree.origin();
  const Window w{robot.array() - config.window_size / 2, robot.array() + config.window_size / 2};
  const CellRect cells{static_cast<int>(std::floor((w.lo.x() - o.x()) / res)),
                       static_cast<int>(std::floor((w.lo.y() - o.y()) / res)),
                       static_cast<int>(std::ceil((w.hi.x() - o.x()) / res)),
                       static_cast<int>(std::ceil((w.hi.y() - o.y()) / res))};
  Roadmap local;
  local.build(tree, roadmap_config, cells);
  const Visibility& v = local.visibility();
  out.status = RepairStatus::Clear;
  for (int attempt = 0; attempt < 8; ++attempt) {
    std::size_t k;
    Vec2 obstacle;
    if (!firstBlocked(v, w, out.path, k, obstacle)) return out;
    const std::vector<Vec2>& p = out.path;
    auto outsideZone = [&](const Vec2& q) {
      return (q - obstacle).norm() > config.safety_radius && w.contains(q) && v.footprintFree(q);
    };
    // Entry: the last node before the obstacle outside its zone (else the robot).
    std::size_t entry = 0;
    for (std::size_t i = k + 1; i-- > 1;) {
      if (outsideZone(p[i])) {
        entry = i;
        break;
      }
    }
    // Exit: the first node after it outside the zone; if the path leaves the window first,
    // the first free point of the path beyond the zone (the detour may end just outside).
    std::vector<Vec2> tail;
    for (std::size_t j = k + 1; j < p.size() && tail.empty(); ++j) {
      if (outsideZone(p[j])) {
        tail.assign(p.begin() + static_cast<std::ptrdiff_t>(j), p.end());
      } else if (!w.contains(p[j]) || j + 1 == p.size()) {
        const Vec2 d = p[j] - p[j - 1];
        const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / res)));
        for (int i = 1; i <= steps && tail.empty(); ++i) {
          const Vec2 q = p[j - 1] + d * (static_cast<double>(i) / steps);
          if ((q - obstacle).norm() > config.safety_radius && v.footprintFree(q)) {
            tail.push_back(q);
            tail.insert(tail.end(), p.begin() + static_cast<std::ptrdiff_t>(j) + (i == steps),
                        p.end());
          }
        }
        if (!w.contains(p[j])) break;
      }
    }
    if (tail.empty()) {
      out.status = RepairStatus::NoLocalPath;
      return out;
    }
    const std::size_t a = local.addPoint(p[entry]), b = local.addPoint(tail.front());
    const ShortestPath sp = shortestPath(search, local.graph(), local.positions(), a, b);
    std::vector<Vec2> detour;
    for (std::size_t n : sp.nodes) detour.push_back(local.positions()[n]);
    local.removeAddedPoints();
    if (!sp.found) {
      out.status = RepairStatus::NoLocalPath;
      return out;
    }
    std::vector<Vec2> repaired(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(entry));
    repaired.insert(repaired.end(), detour.begin(), detour.end());
    repaired.insert(repaired.end(), tail.begin() + 1, tail.end());
    out.first_kept = std::min(out.first_kept, entry);
    out.path = std::move(repaired);
    out.status = RepairStatus::Repaired;
    ++out.replaced;
  }
  return out;
}

}  // namespace planner_quadtree
