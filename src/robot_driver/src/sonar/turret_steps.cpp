#include "robot_driver/sonar/turret_steps.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace robot_driver {
namespace sonar {

TurretSteps::TurretSteps(double step_deg) {
  const double steps = 360.0 / step_deg;
  if (!(step_deg > 0.0) || !std::isfinite(steps) || steps > 65535.0 ||
      std::fabs(steps - std::round(steps)) > 1e-6) {
    throw std::invalid_argument("turret step of " + std::to_string(step_deg) +
                                " deg does not divide 360 deg into whole steps");
  }
  steps_ = static_cast<uint16_t>(std::lround(steps));
  step_rad_ = 2.0 * M_PI / steps_;
}

uint16_t TurretSteps::stepOf(double angle) const {
  if (!std::isfinite(angle)) return 0;
  const double wrapped = std::fmod(angle, 2.0 * M_PI);
  long step = std::lround((wrapped < 0 ? wrapped + 2.0 * M_PI : wrapped) / step_rad_);
  step %= steps_;
  return static_cast<uint16_t>(step);
}

double TurretSteps::angleOf(uint16_t step) const { return (step % steps_) * step_rad_; }

}  // namespace sonar
}  // namespace robot_driver
