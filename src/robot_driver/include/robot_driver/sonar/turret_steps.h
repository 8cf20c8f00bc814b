#pragma once
// The turrets' stepper: positions are whole steps (3 degrees on the thesis robot) counted
// counter-clockwise from the turret's zero, over a full revolution.

#include <cstdint>

namespace robot_driver {
namespace sonar {

class TurretSteps {
 public:
  // step_deg must divide 360 (throws std::invalid_argument otherwise).
  explicit TurretSteps(double step_deg = 3.0);

  uint16_t stepsPerRevolution() const { return steps_; }
  double stepAngle() const { return step_rad_; }
  // Nearest step to `angle` (rad, any value), wrapped into [0, stepsPerRevolution()).
  uint16_t stepOf(double angle) const;
  // Angle of a step, rad in [0, 2 pi). Steps beyond one revolution wrap.
  double angleOf(uint16_t step) const;
  double round(double angle) const { return angleOf(stepOf(angle)); }

 private:
  uint16_t steps_;
  double step_rad_;
};

}  // namespace sonar
}  // namespace robot_driver
