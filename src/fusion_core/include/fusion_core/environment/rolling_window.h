// The planner's local map (thesis Ch. 6: a 2.5 x 2.5 m quadtree map around the robot, 10 cm
// cells): a fixed-size window of the global map centred on the robot's cell, exported every
// period as an OccupancyRaster whose origin moves with the robot (a rolling window, as
// costmap_2d's). Cells the global map does not store are unknown (-1), so the window always has
// the same size, also at the map's edge or before any evidence.
#pragma once

#include "fusion_core/environment/global_map.h"
#include "fusion_core/environment/occupancy_raster.h"

namespace fusion_core::environment {

struct RollingWindowParams {
  double size_m = 2.5;  // side of the square window (m); thesis Ch. 6

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

class RollingWindow {
 public:
  RollingWindow(const GridGeometry& geometry, const RollingWindowParams& params);

  // Side in cells: size_m / resolution, rounded to the nearest odd count so that the robot's
  // cell is the centre one (25 cells at 10 cm -> 25; 2.5 m at 5 cm -> 51).
  std::int32_t cells() const { return cells_; }
  // The window's cells around the robot at (x, y) (m, map frame). Non-finite positions give an
  // empty box.
  CellBox around(double x, double y) const;
  // Exports the window around (x, y) from `map` in `mode` into out (buffer reused); false (out
  // emptied) for a non-finite position.
  bool exportAround(const GlobalMap& map, double x, double y, OccupancyExportMode mode,
                    OccupancyRaster& out) const;

 private:
  GridGeometry geometry_;
  std::int32_t cells_;
};

}  // namespace fusion_core::environment
