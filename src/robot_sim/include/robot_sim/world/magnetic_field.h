#pragma once
// The magnetic environment the compass senses: the magnetic variation (declination) of the
// site and local zones where steel or currents bend the field.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace robot_sim {

struct MagneticDisturbance {
  std::string name;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1.0;    // m; no effect beyond it
  double peak_deg = 0.0;  // heading error at the centre, degrees, clockwise positive
};

class MagneticField {
 public:
  MagneticField() = default;
  // Throws std::invalid_argument for a non-positive radius or non-finite values.
  MagneticField(double variation_deg, std::vector<MagneticDisturbance> disturbances);

  // Declination: angle from true north to magnetic north, degrees, east (clockwise) positive.
  double variationDeg() const { return variation_deg_; }
  // Error the local disturbances add to a heading measured at p, degrees, clockwise positive.
  // Each zone tapers smoothly (raised cosine) from its peak at the centre to zero at its radius.
  double disturbanceDeg(const Eigen::Vector2d& p) const;
  const std::vector<MagneticDisturbance>& disturbances() const { return disturbances_; }

 private:
  double variation_deg_ = 0.0;
  std::vector<MagneticDisturbance> disturbances_;
};

}  // namespace robot_sim
