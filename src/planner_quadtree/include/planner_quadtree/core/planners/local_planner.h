#pragma once
// The local planner (thesis 5.3.3.3-4, "planificador Local"): on a window centred on the robot
// (the environment fusion's rolling local map, 2.5 x 2.5 m), it checks the path against the
// newly seen obstacles and replans only the stretch near an obstacle that blocks it: between
// the last path node before the obstacle and the first one after it that lie outside the
// safety zone around it (thesis: "the first two nodes outside the safety zone"), over the
// roadmap of the window's own corners. Without a local path the caller replans globally.

#include "planner_quadtree/core/quadtree/quadtree.h"
#include "planner_quadtree/core/roadmap/roadmap.h"
#include "planner_quadtree/core/search/astar.h"

#include <cstdint>
#include <string>
#include <vector>

namespace planner_quadtree {

struct LocalPlannerConfig {
  double window_size = 2.5;    // m, side of the square window centred on the robot (6.2.1)
  double safety_radius = 0.5;  // m, the zone around a new obstacle whose nodes are replanned
};

std::string validateLocalPlannerConfig(const LocalPlannerConfig& c);

enum class RepairStatus : std::uint8_t {
  Clear,        // nothing in the window blocks the path: no replan
  Repaired,     // a stretch was replaced
  NoLocalPath,  // blocked and no way around inside the window: replan globally
  Invalid,      // no tree, or a path with fewer than two points
};

const char* toString(RepairStatus s);

struct LocalRepair {
  RepairStatus status = RepairStatus::Invalid;
  std::vector<Vec2> path;      // the whole path after the repair (the input when Clear)
  std::size_t first_kept = 0;  // path[0..first_kept] are unchanged
  std::size_t replaced = 0;    // number of stretches replanned
};

// path[0] is the robot's position. tree: the global quadtree (incrementally updated) or one
// built from the rolling local map.
LocalRepair repairPath(const Quadtree& tree, const RoadmapConfig& roadmap,
                       const LocalPlannerConfig& config, SearchAlgorithm search,
                       const std::vector<Vec2>& path);

}  // namespace planner_quadtree
