#include "robot_sim/sensors/turret_mechanism.h"

#include <gtest/gtest.h>

#include "robot_sim/common/angles.h"

namespace robot_sim {
namespace {

TEST(TurretMechanism, StepsToTheNearestStepAtItsRate) {
  TurretParameters p;
  p.turn_rate = degToRad(90);
  TurretMechanism t(degToRad(3), p);
  EXPECT_NEAR(t.pointTo(degToRad(31)), degToRad(30), 1e-12);
  RandomStream r(1, "turret");
  t.advance(0.2, r);  // 18 degrees
  EXPECT_NEAR(t.angle(), degToRad(18), 1e-9);
  EXPECT_TRUE(t.moving());
  t.advance(1.0, r);
  EXPECT_NEAR(t.angle(), degToRad(30), 1e-9);
  EXPECT_FALSE(t.moving());
  // The short way round: from 30 to -60 through zero.
  t.pointTo(degToRad(-60));
  t.advance(0.5, r);
  EXPECT_NEAR(t.angle(), degToRad(-15), 1e-9);
  t.pointTo(degToRad(179));  // rounds to the step at 180
  t.advance(10, r);
  EXPECT_NEAR(std::abs(t.angle()), M_PI, 1e-9);
}

TEST(TurretMechanism, MissedStepsLeaveAnErrorUntilReset) {
  TurretParameters p;
  p.missed_step_probability = 0.2;
  TurretMechanism t(degToRad(3), p);
  RandomStream r(2, "turret");
  t.pointTo(degToRad(90));
  t.advance(10, r);
  EXPECT_NEAR(t.angle(), degToRad(90), 1e-9);
  EXPECT_LT(t.trueAngle(), t.angle() - degToRad(3));
  t.reset();
  EXPECT_DOUBLE_EQ(t.angle(), 0.0);
  EXPECT_DOUBLE_EQ(t.trueAngle(), 0.0);
}

}  // namespace
}  // namespace robot_sim
