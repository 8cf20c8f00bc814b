// map_server / map_saver files in plain C++ (no ROS): a YAML description and a PGM image.
//   YAML keys: image (path, relative to the YAML's directory), resolution (m/pixel),
//   origin [x, y, yaw] (lower-left pixel's corner, yaw must be 0), negate (0/1),
//   occupied_thresh, free_thresh, mode (trinary; scale is read as trinary).
//   Reading (map_server): p = (255 - v) / 255 (negate: v / 255); p > occupied_thresh -> 100,
//   p < free_thresh -> 0, else -1. Image row 0 is the TOP of the map (highest y).
//   Writing (map_saver): value >= occupied -> 0 (black), 0 <= value <= free -> 254 (white),
//   otherwise 205 (grey); the YAML gets occupied_thresh 0.65 and free_thresh 0.196 as map_saver
//   writes, which reads those pixels back as 100 / 0 / -1.
// Both P5 (binary) and P2 (ASCII) PGMs are read, maxval up to 255 (larger is rejected).
#pragma once

#include "fusion_core/environment/occupancy_raster.h"

#include <stdexcept>
#include <string>

namespace fusion_core::environment {

class MapIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws MapIoError with the file and the reason (missing key, bad value, unreadable image...).
OccupancyRaster readMapServerMap(const std::string& yaml_path);

struct MapSaveThresholds {
  int occupied_percent = 64;  // value >= this -> occupied (the map's 0.64)
  int free_percent = 36;      // 0 <= value <= this -> free
};

// Writes <yaml_path> and the image beside it (same name, .pgm; the YAML names it relatively).
// Throws MapIoError if a file cannot be written or the raster is inconsistent.
void writeMapServerMap(const OccupancyRaster& raster, const std::string& yaml_path,
                       const MapSaveThresholds& thresholds = {});

}  // namespace fusion_core::environment
