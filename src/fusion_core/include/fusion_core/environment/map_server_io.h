// map_server / map_saver files in plain C++ (no ROS): a YAML description and an image.
//   YAML keys: image (path, relative to the YAML's directory), resolution (m/pixel),
//   origin [x, y, yaw] (lower-left pixel's corner, yaw must be 0), negate (0/1, default 0),
//   occupied_thresh, free_thresh, mode (trinary (default) or scale; raw is refused).
//   Reading (map_server's image_loader): v = mean of the pixel's colour channels (in trinary
//   mode an alpha channel is averaged in too, as map_server does), negate: v = 255 - v;
//   occ = (255 - v) / 255, then mapServerValue(occ). Image row 0 is the TOP of the map.
//   Images: PGM P5/P2 (maxval <= 255, read here) and anything 8-bit OpenCV's imread decodes
//   (PNG with or without alpha, ...).
//   Writing (map_saver): value >= occupied -> 0 (black), 0 <= value <= free -> 254 (white),
//   otherwise 205 (grey); the YAML gets occupied_thresh 0.65 and free_thresh 0.196 as map_saver
//   writes, which reads those pixels back as 100 / 0 / -1.
//   Writing the probabilities (scale mode): a PNG whose grey is 255 (1 - value / 100), alpha 0
//   on unknown cells; map_server reads it as the scale-mode map of the same thresholds.
#pragma once

#include "fusion_core/environment/occupancy_raster.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

// map_server's interpretation of an occupancy probability (its YAML's mode, occupied_thresh,
// free_thresh).
enum class MapServerMode { kTrinary, kScale };

struct MapServerInterpretation {
  MapServerMode mode = MapServerMode::kTrinary;
  double occupied_thresh = 0.65;  // map_server's defaults
  double free_thresh = 0.196;

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

// "trinary" / "scale"; std::invalid_argument otherwise (raw: its values are not probabilities).
MapServerMode parseMapServerMode(const std::string& text);
const char* mapServerModeName(MapServerMode mode);

// map_server's cell value for occupancy probability `occ`: 100 if occ > occupied_thresh, 0 if
// occ < free_thresh; otherwise -1 in trinary mode (or for a transparent pixel), and in scale
// mode 99 (occ - free_thresh) / (occupied_thresh - free_thresh) truncated, as map_server does.
// costmap_2d's static layer and amcl treat only 100 as an obstacle and -1 as unknown.
std::int8_t mapServerValue(double occ, const MapServerInterpretation& how,
                           bool transparent = false);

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

// Writes <yaml_path> (mode: scale, the given thresholds) and a PNG beside it (same name, .png)
// that keeps the raster's probabilities (values 0-100 as percent, -1 unknown): grey
// round(255 (1 - value / 100)), opaque; unknown cells transparent with the grey of the
// thresholds' midpoint, which map_server reads as -1. Throws MapIoError as above.
void writeMapServerScaleMap(const OccupancyRaster& probability, const std::string& yaml_path,
                            const MapServerInterpretation& thresholds);

}  // namespace fusion_core::environment
