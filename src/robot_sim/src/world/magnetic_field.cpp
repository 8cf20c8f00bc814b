#include "robot_sim/world/magnetic_field.h"

#include <cmath>
#include <stdexcept>

#include "robot_sim/common/angles.h"

namespace robot_sim {

MagneticField::MagneticField(double variation_deg, std::vector<MagneticDisturbance> disturbances)
    : variation_deg_(variation_deg), disturbances_(std::move(disturbances)) {
  if (!std::isfinite(variation_deg)) throw std::invalid_argument("magnetic variation not finite");
  for (const auto& d : disturbances_)
    if (!(d.radius > 0.0) || !d.centre.allFinite() || !std::isfinite(d.peak_deg))
      throw std::invalid_argument("magnetic disturbance '" + d.name + "' is invalid");
}

double MagneticField::disturbanceDeg(const Eigen::Vector2d& p) const {
  double sum = 0.0;
  for (const auto& d : disturbances_) {
    const double r = (p - d.centre).norm();
    if (r < d.radius) sum += d.peak_deg * 0.5 * (1.0 + std::cos(kPi * r / d.radius));
  }
  return sum;
}

}  // namespace robot_sim
