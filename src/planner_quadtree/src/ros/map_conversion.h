#pragma once
// The planner's map inputs as the core's OccupancyGrid: nav_msgs/OccupancyGrid (any mapper:
// the environment fusion, map_server, a SLAM node), its map_msgs/OccupancyGridUpdate
// patches, and octomap_msgs/Octomap (the environment fusion's one-layer tree), sliced in z.

#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <octomap_msgs/Octomap.h>

#include <string>

#include "planner_quadtree/core/map/occupancy_grid.h"

namespace planner_quadtree {
namespace ros_adapter {

// Empty string, or why the message was refused (rotated origin, bad size or values).
std::string fromMessage(const nav_msgs::OccupancyGrid& msg, OccupancyGrid* grid);

// Applies a patch to `grid` (the last full map); `changed` gets its cells. Empty string, or
// why it was refused (outside the map, wrong data size); the grid is then unchanged.
std::string applyUpdate(const map_msgs::OccupancyGridUpdate& msg, OccupancyGrid* grid,
                        CellRect* changed);

// The leaves of the tree with centres in [min_z, max_z], as beliefs (Probability encoding;
// cells no leaf covers are unknown), on a grid of the tree's resolution aligned to it.
std::string fromOctomap(const octomap_msgs::Octomap& msg, double min_z, double max_z,
                        OccupancyGrid* grid);

// The bounding box of the cells whose values differ (same geometry), empty if none.
CellRect changedCells(const OccupancyGrid& before, const OccupancyGrid& after);
bool sameGeometry(const OccupancyGrid& a, const OccupancyGrid& b);

}  // namespace ros_adapter
}  // namespace planner_quadtree
