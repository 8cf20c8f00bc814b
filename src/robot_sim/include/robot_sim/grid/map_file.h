#pragma once
// Reading maps in map_server format: a YAML file (image, resolution, origin, negate,
// occupied_thresh, free_thresh, mode) and a PGM image whose first row is the top of the map.

#include <cstdint>
#include <string>
#include <vector>

#include "robot_sim/grid/occupancy_grid.h"

namespace robot_sim {

struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // row-major, row 0 at the top
};

// Reads a binary (P5) or ASCII (P2) 8-bit PGM. Throws std::runtime_error naming the file and
// the problem for anything else.
GrayImage readPgm(const std::string& path);
void writePgm(const std::string& path, const GrayImage& image);

// Loads a map_server YAML file and its image. Throws std::runtime_error with the file name and
// the offending key. The image path is relative to the YAML file's folder.
OccupancyGrid loadMapYaml(const std::string& yaml_path);

}  // namespace robot_sim
