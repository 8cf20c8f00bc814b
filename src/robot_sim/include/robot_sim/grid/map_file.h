#pragma once
// Worlds in map_server format (a YAML file and a PGM image whose first row is the top of the
// map), read with fusion_core's map_server loader: the simulator's true world and the map the
// fusion is given are parsed by the same code.

#include <string>

#include "robot_sim/grid/occupancy_grid.h"

namespace robot_sim {

// Loads a map_server YAML file and its image (relative to the YAML file's folder) as cell
// states: occupied above occupied_thresh, free below free_thresh, unknown between. Throws
// std::runtime_error (fusion_core's MapIoError) naming the file and the problem.
OccupancyGrid loadMapYaml(const std::string& yaml_path);

}  // namespace robot_sim
