#include "planner_quadtree/core/navigation/trajectory_generator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

TEST(TrajectoryGenerator, StraightLineTowardsTheSetpoint) {
  const DifferentialDriveConfig c;
  const Reference r = generateReference(c, {0, 0, 0}, {2, 0, 0}, 0.1);
  EXPECT_NEAR(r.pose.x, 0.05, 1e-12);  // 0.1 m/s for 0.5 s
  EXPECT_NEAR(r.speeds.v, 0.1, 1e-12);
  EXPECT_NEAR(r.speeds.left, r.speeds.right, 1e-12);
  // Close to the setpoint: no overshoot within the period.
  EXPECT_NEAR(generateReference(c, {0, 0, 0}, {0.02, 0, 0}, 0.1).pose.x, 0.02, 1e-12);
}

TEST(TrajectoryGenerator, RotatesInPlaceWhenFacingAway) {
  const DifferentialDriveConfig c;
  const Reference r = generateReference(c, {0, 0, 0}, {0, 2, 0}, 0.1);
  EXPECT_EQ(r.speeds.v, 0.0);
  EXPECT_NEAR(r.speeds.w, 0.5, 1e-12);  // saturated yaw rate
  EXPECT_NEAR(r.speeds.right, -r.speeds.left, 1e-12);
  EXPECT_NEAR(r.pose.theta, 0.25, 1e-12);
  // At the setpoint position it turns to the setpoint's heading.
  const Reference turn = generateReference(c, {1, 1, 0}, {1, 1, 0.1}, 0.1);
  EXPECT_NEAR(turn.pose.theta, 0.1, 1e-12);
  EXPECT_EQ(turn.speeds.v, 0.0);
}

TEST(TrajectoryGenerator, KinematicsOfEquation51) {
  const WheelSpeeds w = fromWheels(0.1, 0.2, 0.5);
  EXPECT_NEAR(w.v, 0.15, 1e-12);
  EXPECT_NEAR(w.w, 0.2, 1e-12);
  const WheelSpeeds back = fromTwist(w.v, w.w, 0.5);
  EXPECT_NEAR(back.left, 0.1, 1e-12);
  EXPECT_NEAR(back.right, 0.2, 1e-12);
  DifferentialDriveConfig bad;
  bad.track = 0.0;
  EXPECT_NE(validateDifferentialDriveConfig(bad), "");
}

}  // namespace
}  // namespace planner_quadtree
