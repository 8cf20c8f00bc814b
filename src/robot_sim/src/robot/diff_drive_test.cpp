#include "robot_sim/robot/diff_drive.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class DiffDriveTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  World world{testing::room(20.0), SurfaceParameters{}, {}};

  MotionParameters noiseless() const {
    MotionParameters p;
    p.speed_noise_stddev = 0.0;
    p.slip_stddev = 0.0;
    return p;
  }
  void run(DiffDrive& d, double seconds, double dt = 0.01) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
      d.tick(dt, world);
      d.integrate(dt);
    }
  }
};

TEST_F(DiffDriveTest, DrivesStraightAtTheCommandedSpeed) {
  DiffDrive d(robot, noiseless(), {5, 10, 0}, 1);
  d.command(0.5, 0.5);
  run(d, 10.0);
  // 10 s at 0.5 m/s, less the motor's lag (tau = 0.15 s).
  EXPECT_NEAR(d.pose().x, 5 + 5.0 - 0.5 * 0.15, 0.01);
  EXPECT_NEAR(d.pose().y, 10, 1e-9);
  EXPECT_NEAR(d.linearVelocity(), 0.5, 1e-6);
  EXPECT_NEAR(d.leftAngle(), (d.pose().x - 5) / robot.wheels.radius, 1e-6);
}

TEST_F(DiffDriveTest, TurnsAtTheRateTheWheelsGive) {
  DiffDrive d(robot, noiseless(), {10, 10, 0}, 1);
  d.command(-0.2, 0.2);
  run(d, 3.0);
  EXPECT_NEAR(d.angularVelocity(), 0.4 / robot.wheels.track, 1e-6);
  EXPECT_NEAR(d.pose().x, 10, 1e-9);
}

TEST_F(DiffDriveTest, ClampsCommandsToTheMaximumWheelSpeed) {
  DiffDrive d(robot, noiseless(), {2, 10, 0}, 1);
  d.command(3.0, 3.0);
  EXPECT_DOUBLE_EQ(d.commandedLeft(), robot.wheels.max_speed);
  run(d, 2.0);
  EXPECT_NEAR(d.linearVelocity(), robot.wheels.max_speed, 1e-5);
  double l, r;
  wheelSpeedsFor(1.0, 2.0, 0.5, 1.0, l, r);  // 0.5 and 1.5 scaled to keep the curvature
  EXPECT_NEAR(r, 1.0, 1e-12);
  EXPECT_NEAR(l, 1.0 / 3.0, 1e-12);
}

TEST_F(DiffDriveTest, StopsAtAWallAndCountsTheCollision) {
  DiffDrive d(robot, noiseless(), {18, 10, 0}, 1);
  d.command(0.5, 0.5);
  run(d, 10.0);
  EXPECT_TRUE(d.blocked());
  EXPECT_EQ(d.collisions(), 1u);
  // The wall's face is at 19.9; contact is decided on cell centres (half a cell, 2.5 cm).
  EXPECT_LT(d.pose().x + robot.footprint.length / 2, 19.9 + 0.025 + 1e-9);
  EXPECT_GT(d.pose().x + robot.footprint.length / 2, 19.85);
  const double touching = d.pose().x;
  d.command(-0.5, -0.5);  // it can back off
  run(d, 1.0);
  EXPECT_FALSE(d.blocked());
  EXPECT_LT(d.pose().x, touching - 0.3);
}

TEST_F(DiffDriveTest, SlipMakesTheGroundMotionDifferFromTheWheels) {
  MotionParameters p = noiseless();
  p.slip_mean = 0.05;
  p.radius_scale_right = 1.01;
  DiffDrive d(robot, p, {2, 10, 0}, 1);
  d.command(0.5, 0.5);
  run(d, 10.0);
  const double wheel_distance = d.leftAngle() * robot.wheels.radius;
  EXPECT_NEAR(d.pose().x - 2, wheel_distance * 0.95 * 1.005, 0.01);
  EXPECT_GT(d.pose().yaw, 0.0);  // the right wheel covers more ground: it turns left
}

TEST_F(DiffDriveTest, NoiseIsReproducibleForASeed) {
  MotionParameters p;
  DiffDrive a(robot, p, {5, 10, 0}, 7), b(robot, p, {5, 10, 0}, 7), c(robot, p, {5, 10, 0}, 8);
  for (DiffDrive* d : {&a, &b, &c}) {
    d->command(0.5, 0.4);
    run(*d, 5.0);
  }
  EXPECT_DOUBLE_EQ(a.pose().x, b.pose().x);
  EXPECT_DOUBLE_EQ(a.pose().yaw, b.pose().yaw);
  EXPECT_NE(a.pose().x, c.pose().x);
}

TEST(IntegrateArc, MatchesTheCircle) {
  const Pose2 p = integrateArc({0, 0, 0}, 1.0, 1.0, M_PI);  // half a turn of radius 1
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(p.yaw), M_PI, 1e-12);
}

}  // namespace
}  // namespace robot_sim
