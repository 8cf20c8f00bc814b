#include "robot_driver/sonar/turret_steps.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace sonar {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(TurretSteps, ThreeDegreeStepper) {
  const TurretSteps s(3.0);
  EXPECT_EQ(s.stepsPerRevolution(), 120);
  EXPECT_EQ(s.stepOf(0.0), 0);
  EXPECT_EQ(s.stepOf(4.4 * kDeg), 1);
  EXPECT_EQ(s.stepOf(4.6 * kDeg), 2);
  EXPECT_EQ(s.stepOf(359.0 * kDeg), 0);   // rounds up to a full turn = step 0
  EXPECT_EQ(s.stepOf(-3.0 * kDeg), 119);  // clockwise of zero
  EXPECT_EQ(s.stepOf(723.0 * kDeg), 1);
  EXPECT_NEAR(s.angleOf(60), M_PI, 1e-12);
  EXPECT_NEAR(s.round(100.0 * kDeg), 99.0 * kDeg, 1e-12);
  EXPECT_EQ(s.stepOf(std::nan("")), 0);
}

TEST(TurretSteps, RejectsStepsThatDoNotDivideTheCircle) {
  EXPECT_THROW(TurretSteps(7.0), std::invalid_argument);
  EXPECT_THROW(TurretSteps(0.0), std::invalid_argument);
  EXPECT_THROW(TurretSteps(-3.0), std::invalid_argument);
  EXPECT_NO_THROW(TurretSteps(1.8));
}

}  // namespace
}  // namespace sonar
}  // namespace robot_driver
