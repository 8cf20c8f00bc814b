#include "robot_sim/grid/occupancy_grid.h"

#include <algorithm>

namespace robot_sim {

std::size_t OccupancyGrid::count(CellState s) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), s));
}

}  // namespace robot_sim
