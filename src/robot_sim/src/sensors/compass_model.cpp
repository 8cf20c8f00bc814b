#include "robot_sim/sensors/compass_model.h"

#include <cmath>

namespace robot_sim {
namespace {

// Signed difference a - b of two headings, in (-180, 180].
double headingDifference(double a, double b) { return radToDeg(wrapAngle(degToRad(a - b))); }

}  // namespace

double magneticHeadingDeg(double true_heading_deg, double variation_deg) {
  return wrapDegrees360(true_heading_deg - variation_deg);
}

double CompassModel::sensedHeadingDeg(double yaw, const Eigen::Vector2d& position,
                                      const MagneticField& field) const {
  const double magnetic = magneticHeadingDeg(trueHeadingDeg(yaw), field.variationDeg());
  return wrapDegrees360(parameters_.deviation.sensorFromMagnetic(magnetic) +
                        field.disturbanceDeg(position));
}

void CompassModel::integrate(double dt, double sensed_heading_deg) {
  if (dt <= 0.0) return;
  const double tau = parameters_.time_constant;
  const double gain = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
  // Follow the shorter way round, as the needle does.
  lagged_deg_ =
      wrapDegrees360(lagged_deg_ + gain * headingDifference(sensed_heading_deg, lagged_deg_));
}

double CompassModel::read(RandomStream& random, double offset_deg) const {
  double h = lagged_deg_ + random.gaussian(parameters_.noise_stddev_deg) + offset_deg;
  if (parameters_.resolution_deg > 0.0)
    h = std::round(h / parameters_.resolution_deg) * parameters_.resolution_deg;
  return wrapDegrees360(h);
}

}  // namespace robot_sim
