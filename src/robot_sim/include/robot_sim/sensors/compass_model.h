#pragma once
// The Azimuth 314AC magnetic compass. It senses the direction of the local magnetic field:
// the site's variation, the robot's own deviation (the driver's deviation table, read the
// other way: the sensor heading that the table corrects to the magnetic heading) and the
// local disturbance zones. Its reading
// follows that direction as a first-order system with time constant tau (thesis eq. 3.81,
// tau = 4 s), with noise and a 0.1 degree resolution.
//
// Headings are degrees clockwise from north, [0, 360); the map's +y axis is true north
// (REP-103 ENU), so the true heading is 90 - yaw.

#include "robot_driver/compass/deviation_table.h"
#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"
#include "robot_sim/world/magnetic_field.h"

namespace robot_sim {

struct CompassParameters {
  double time_constant = 4.0;     // s
  double noise_stddev_deg = 1.0;  // Table 6-1 / App. D: R_c = pi/180, read as sigma = 1 deg
  double resolution_deg = 0.1;    // App. C
  // Deviation of the installed compass, as the driver's table: magnetic = sensor + deviation.
  robot_driver::compass::DeviationTable deviation;
};

// The magnetic heading for a true heading and the site's variation (east positive).
double magneticHeadingDeg(double true_heading_deg, double variation_deg);
inline double trueHeadingDeg(double yaw) { return wrapDegrees360(90.0 - radToDeg(yaw)); }

class CompassModel {
 public:
  explicit CompassModel(const CompassParameters& parameters) : parameters_(parameters) {}

  // What the sensing element points to now (no lag, no noise), degrees [0, 360).
  double sensedHeadingDeg(double yaw, const Eigen::Vector2d& position,
                          const MagneticField& field) const;
  // Starts with a settled reading.
  void start(double sensed_heading_deg) { lagged_deg_ = wrapDegrees360(sensed_heading_deg); }
  // Advances the first-order lag by dt towards the sensed heading.
  void integrate(double dt, double sensed_heading_deg);
  double laggedHeadingDeg() const { return lagged_deg_; }
  // A reading: the lagged heading plus noise and an offset (a fault's error), quantised.
  double read(RandomStream& random, double offset_deg = 0.0) const;

 private:
  CompassParameters parameters_;
  double lagged_deg_ = 0.0;
};

}  // namespace robot_sim
