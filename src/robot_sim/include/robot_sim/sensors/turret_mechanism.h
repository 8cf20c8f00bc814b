#pragma once
// The stepper that turns a sonar turret (3 degree steps, 0-360 degrees, App. C). The board
// counts the steps it commands; a step the motor misses makes the real angle lag the count
// until a reset ("resetear", Ch. 6) drives the turret to its zero reference again.

#include "robot_sim/common/random_stream.h"

namespace robot_sim {

struct TurretParameters {
  double turn_rate = 3.14159265358979323846;  // rad/s (180 deg/s); the thesis gives none
  double missed_step_probability = 0.0;       // per step
};

class TurretMechanism {
 public:
  TurretMechanism(double step, const TurretParameters& parameters);

  // Turns to the step nearest `angle` (rad from the zero, counter-clockwise), the short way.
  // Returns the rounded angle.
  double pointTo(double angle);
  void reset();
  void advance(double dt, RandomStream& random);

  // The angle the board believes (its step count), in (-pi, pi].
  double angle() const;
  // The angle the turret really points to.
  double trueAngle() const;
  bool moving() const { return target_ != steps_; }

 private:
  int wrapSteps(int s) const;

  double step_;
  int steps_per_turn_;
  TurretParameters parameters_;
  int steps_ = 0;  // counted position
  int target_ = 0;
  int missed_ = 0;      // counted but not made
  double phase_ = 0.0;  // time accumulated towards the next step
};

}  // namespace robot_sim
