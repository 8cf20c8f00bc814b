#include "robot_sim/grid/map_file.h"

#include "fusion_core/environment/map_server_io.h"

namespace robot_sim {

OccupancyGrid loadMapYaml(const std::string& yaml_path) {
  namespace env = fusion_core::environment;
  const env::OccupancyRaster raster = env::readMapServerMap(yaml_path);
  OccupancyGrid grid(GridGeometry(raster.resolution, {raster.origin_x, raster.origin_y},
                                  raster.width, raster.height));
  for (int row = 0; row < raster.height; ++row) {
    for (int column = 0; column < raster.width; ++column) {
      const int8_t v = raster.at(column, row);
      grid.set({column, row}, v == env::OccupancyRaster::kUnknown
                                  ? CellState::kUnknown
                                  : (v > 0 ? CellState::kOccupied : CellState::kFree));
    }
  }
  return grid;
}

}  // namespace robot_sim
