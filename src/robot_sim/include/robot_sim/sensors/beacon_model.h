#pragma once
// The ultrasonic beacon system: receivers on the robot measure their range to fixed
// emitters (40 kHz, rosettes, so omnidirectional). An emitter hidden behind an obstacle, as
// seen from above, gives no range (thesis 6.3.2.2); so does one beyond the maximum range.

#include <Eigen/Core>

#include "robot_sim/common/random_stream.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct BeaconParameters {
  double range_stddev = 0.02;  // m (robot.yaml; Table 6-1 R = 0.02, App. C "centimetres")
  double max_range = 15.0;     // m; the thesis shows a limited range but gives no figure
  // Obstacle cells nearer than this to the emitter do not occlude it: emitters hang on walls.
  double emitter_clearance = 0.15;  // m
};

// True when the straight line from receiver to emitter crosses no occupied cell.
bool lineOfSight(const World& world, const Eigen::Vector2d& receiver,
                 const Eigen::Vector2d& emitter, double emitter_clearance);

struct BeaconMeasurement {
  bool valid = false;
  double range = 0.0;       // m, with noise
  double true_range = 0.0;  // m, 3-D distance
  bool occluded = false;
};

BeaconMeasurement measureBeacon(const World& world, const Eigen::Vector3d& receiver,
                                const Eigen::Vector3d& emitter, const BeaconParameters& parameters,
                                RandomStream& random);

}  // namespace robot_sim
