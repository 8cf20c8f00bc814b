#pragma once
// Small worlds built in memory for the unit tests.

#include <cmath>
#include <string>

#include "robot_sim/grid/occupancy_grid.h"
#include "robot_sim/world/world_description.h"

namespace robot_sim {
namespace testing {

// A free grid of w x h metres at `resolution`, origin at (0, 0).
inline OccupancyGrid emptyGrid(double w, double h, double resolution = 0.05) {
  return OccupancyGrid(GridGeometry(resolution, {0.0, 0.0},
                                    static_cast<int>(std::lround(w / resolution)),
                                    static_cast<int>(std::lround(h / resolution))));
}

// Marks the cells whose centres lie in [x0, x1] x [y0, y1] occupied.
inline void fillBox(OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  const GridGeometry& geo = g.geometry();
  for (int y = 0; y < geo.height(); ++y)
    for (int x = 0; x < geo.width(); ++x) {
      const Eigen::Vector2d c = geo.centre({x, y});
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1)
        g.set({x, y}, CellState::kOccupied);
    }
}

// A square room of side `size` with 0.1 m walls on its border.
inline OccupancyGrid room(double size, double resolution = 0.05) {
  OccupancyGrid g = emptyGrid(size, size, resolution);
  fillBox(g, 0, 0, size, 0.1);
  fillBox(g, 0, size - 0.1, size, size);
  fillBox(g, 0, 0, 0.1, size);
  fillBox(g, size - 0.1, 0, size, size);
  return g;
}

inline WorldDescription roomWorld(double size = 10.0) {
  WorldDescription w;
  w.name = "test_room";
  w.truth = room(size);
  w.prior = w.truth;
  w.start = {size / 2, size / 2, 0.0};
  w.emitters = {{"emitter_0", {0.5, size - 0.5, 2.5}},
                {"emitter_1", {size - 0.5, size - 0.5, 2.5}}};
  return w;
}

inline std::string robotDescriptionFile() { return ROBOT_DESCRIPTION_FILE; }
inline std::string sourceDir() { return ROBOT_SIM_SOURCE_DIR; }

}  // namespace testing
}  // namespace robot_sim
