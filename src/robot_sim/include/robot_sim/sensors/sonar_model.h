#pragma once
// Ultrasonic ranging by a walk over the beam cone (Leonard's sonar model). Cells are visited
// in order of distance from the transducer; every occupied cell casts an angular shadow on
// what lies behind it. The first visible occupied cell that sends the pulse back gives the
// echo: a corner, edge or post (diffuse) anywhere in the beam, or a plane seen within the
// critical angle of its normal. A plane seen more obliquely reflects the pulse away (a
// specular miss): the walk goes on, and finds either a farther echo or none. Echoes from
// nearer than the dead zone are masked by the transducer's ringing. Range noise, random
// misses (weak echoes) and spurious echoes (crosstalk, noise) are applied on top.

#include <Eigen/Core>

#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct SonarParameters {
  double half_angle = 0.2182;            // rad, half the beam's full cone angle
  double min_range = 0.30;               // m, dead zone
  double max_range = 5.0;                // m
  double critical_angle = 0.3491;        // rad (20 deg): steeper incidence reflects away
  double range_stddev = 0.01;            // m, range noise at zero range
  double range_stddev_per_metre = 0.01;  // extra noise per metre of range
  double miss_probability = 0.01;        // an echo too weak to be detected
  double spurious_probability = 0.02;    // a false echo, uniform over [min_range, max_range]
};

struct Echo {
  bool found = false;
  double range = 0.0;  // m, to the reflecting cell's near face
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double incidence = 0.0;
  bool masked_by_dead_zone = false;  // an echo arrived while the transducer was ringing
};

// The noise-free echo of a pulse fired from `pose` (position and beam axis in the map).
Echo traceEcho(const World& world, const Pose2& pose, const SonarParameters& parameters);

struct SonarMeasurement {
  bool echo = false;
  double range = 0.0;
};

// One transducer's reading: the traced echo with range noise, misses and spurious echoes.
// `path_range` replaces the echo's range when the receiver is not at the emitter (turrets).
SonarMeasurement measureSonar(const Echo& echo, double path_range,
                              const SonarParameters& parameters, RandomStream& random);

}  // namespace robot_sim
