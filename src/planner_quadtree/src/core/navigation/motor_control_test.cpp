#include "planner_quadtree/core/navigation/motor_control.h"

#include <gtest/gtest.h>

namespace planner_quadtree {
namespace {

TEST(MotorControl, DrivesTowardsTheSetpointAndStopsOnTheWatchdog) {
  MotorControl mc;
  EXPECT_EQ(mc.step(0.0).stop, StopReason::NoPose);
  mc.setPose(0.0, {0, 0, 0}, 0.01, 0.01, 0.01);
  mc.setSetpoint(0.0, {1, 0, 0}, 0.1);
  const MotorCommand go = mc.step(0.5);
  EXPECT_EQ(go.stop, StopReason::None);
  EXPECT_GT(go.wheels.v, 0.0);
  EXPECT_NEAR(go.wheels.w, 0.0, 1e-9);
  mc.setPose(2.0, {0.05, 0, 0}, 0.01, 0.01, 0.01);
  const MotorCommand stale = mc.step(2.0);  // last setpoint at 0 s
  EXPECT_EQ(stale.stop, StopReason::SetpointTimeout);
  EXPECT_EQ(stale.wheels.left, 0.0);
  EXPECT_EQ(stale.wheels.right, 0.0);
  mc.setBumper(true);
  mc.setSetpoint(2.0, {1, 0, 0}, 0.1);
  EXPECT_EQ(mc.step(2.1).stop, StopReason::Bumper);
}

}  // namespace
}  // namespace planner_quadtree
