#pragma once
// A camera image rendered from the world for the vision sensor: a 2.5-D ray caster. Each
// image column casts one ray over the grid; the first occupied cell is drawn as a vertical
// face (walls wall_height high, moving obstacles their own height) shaded by its angle to the
// ray and its distance, above a floor and below a ceiling. Corners and edges (diffuse cells)
// are drawn darker, which gives the contrast that vision needs (thesis 4.7.3). An object
// hides everything behind it, whatever its height. A pinhole model with square pixels:
// fx = fy = (width / 2) / tan(fov / 2), principal point at the image centre.

#include <cstdint>
#include <string>
#include <vector>

#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct CameraParameters {
  std::string name = "left";
  Pose2 mount;                                // in base_link
  double z = 1.0;                             // m
  double field_of_view = 0.7853981633974483;  // rad, horizontal (45 degrees, thesis 4.7.3)
  int width = 320;
  int height = 240;
  double rate = 1.0;          // Hz
  double max_range = 15.0;    // m
  double noise_stddev = 2.0;  // grey levels per channel
  bool depth = true;          // also render a depth image (32FC1, m)
};

struct CameraFrame {
  double stamp = 0.0;
  std::string name;
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::vector<uint8_t> rgb;  // row-major rgb8, row 0 at the top
  std::vector<float> depth;  // row-major, m along the optical axis; NaN where nothing is seen
};

// Renders what a camera at `pose` (in the map) and height `z` sees. `offset` and
// `extra_noise` (grey levels) come from faults.
void renderCamera(const World& world, const Pose2& pose, const CameraParameters& parameters,
                  RandomStream& random, CameraFrame& frame, double offset = 0.0,
                  double extra_noise = 0.0);

}  // namespace robot_sim
