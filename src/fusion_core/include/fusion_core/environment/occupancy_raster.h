// An occupancy image in the layout of nav_msgs/OccupancyGrid: int8 values 0-100 (probability of
// occupancy in percent) or -1 (unknown), row-major starting at the cell of the lower-left corner
// (origin), x fastest. The ROS adapter copies it into OccupancyGrid / OccupancyGridUpdate without
// any logic; map_server_io.h reads and writes it as a map_server PGM + YAML.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

#include <cstdint>
#include <vector>

namespace fusion_core::environment {

struct OccupancyRaster {
  static constexpr std::int8_t kUnknown = -1;

  double resolution = 0.1;  // m per cell
  double origin_x = 0.0;    // m, world position of the lower-left corner of cell (0, 0) of data
  double origin_y = 0.0;
  std::int32_t width = 0;  // cells
  std::int32_t height = 0;
  // Global index of data's first cell in the map that exported it (so that an update's x/y
  // offset inside a full export is first_cell - full.first_cell).
  CellIndex first_cell;
  std::vector<std::int8_t> data;

  std::int8_t at(std::int32_t column, std::int32_t row) const {
    return data[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(column)];
  }
};

}  // namespace fusion_core::environment
