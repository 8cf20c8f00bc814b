#include "robot_sim/sensors/turret_mechanism.h"

#include <cmath>

#include "robot_sim/common/angles.h"

namespace robot_sim {

TurretMechanism::TurretMechanism(double step, const TurretParameters& parameters)
    : step_(step),
      steps_per_turn_(std::max(1, static_cast<int>(std::lround(2 * kPi / step)))),
      parameters_(parameters) {}

int TurretMechanism::wrapSteps(int s) const {
  s %= steps_per_turn_;
  if (s < 0) s += steps_per_turn_;
  return s;
}

double TurretMechanism::pointTo(double angle) {
  if (!std::isfinite(angle)) return this->angle();
  target_ = wrapSteps(static_cast<int>(std::lround(wrapAngle(angle) / step_)));
  return wrapAngle(target_ * step_);
}

void TurretMechanism::reset() {
  steps_ = target_ = missed_ = 0;
  phase_ = 0.0;
}

void TurretMechanism::advance(double dt, RandomStream& random) {
  if (!moving()) {
    phase_ = 0.0;
    return;
  }
  const double step_time = parameters_.turn_rate > 0.0 ? step_ / parameters_.turn_rate : 0.0;
  phase_ += dt;
  while (moving() && phase_ >= step_time) {
    phase_ -= step_time;
    int diff = wrapSteps(target_ - steps_);
    const int direction = diff <= steps_per_turn_ / 2 ? 1 : -1;
    steps_ = wrapSteps(steps_ + direction);
    if (random.bernoulli(parameters_.missed_step_probability)) missed_ += direction;
  }
  if (!moving()) phase_ = 0.0;
}

double TurretMechanism::angle() const { return wrapAngle(steps_ * step_); }
double TurretMechanism::trueAngle() const { return wrapAngle((steps_ - missed_) * step_); }

}  // namespace robot_sim
