#include "robot_sim/robot/diff_drive.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class DiffDriveTest : public ::testing::Test {
 protected:
  RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  World world{testing::room(20.0), SurfaceParameters{}, {}};

  // No noise and the true robot exactly robot.yaml's.
  MotionParameters noiseless() const {
    MotionParameters p = systematicOnly();
    p.radius_scale_left = p.radius_scale_right = p.track_scale = 1.0;
    return p;
  }
  // No noise, the default systematic errors.
  MotionParameters systematicOnly() const {
    MotionParameters p;
    p.speed_noise_stddev = 0.0;
    p.slip_stddev = 0.0;
    return p;
  }
  // Dead reckoning from the wheel rotations with robot.yaml's radius and track: (distance, yaw).
  std::pair<double, double> odometry(const DiffDrive& d) const {
    const double l = d.leftAngle() * robot.wheels.radius, r = d.rightAngle() * robot.wheels.radius;
    return {(l + r) / 2, (r - l) / robot.wheels.track};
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

TEST_F(DiffDriveTest, SystematicErrorsAreOnByDefaultAndMakeDeadReckoningDrift) {
  const MotionParameters p = systematicOnly();
  EXPECT_NE(p.radius_scale_left, 1.0);
  EXPECT_NE(p.radius_scale_right, 1.0);
  EXPECT_NE(p.track_scale, 1.0);
  // Straight: the wheels turn alike, so odometry says straight on; the right wheel's larger
  // effective radius turns the robot left.
  DiffDrive d(robot, p, {2, 10, 0}, 1);
  d.command(0.4, 0.4);
  run(d, 10.0);
  const auto [distance, odometry_yaw] = odometry(d);
  EXPECT_NEAR(odometry_yaw, 0.0, 1e-9);
  const double true_yaw = distance * (p.radius_scale_right - p.radius_scale_left) /
                          (robot.wheels.track * p.track_scale);
  EXPECT_NEAR(d.pose().yaw, true_yaw, 1e-6);
  EXPECT_GT(d.pose().yaw, 0.01);  // 0.6 degrees over 4 m
  // Turning in place: odometry with robot.yaml's narrower track overestimates the rotation.
  DiffDrive t(robot, p, {10, 10, 0}, 1);
  t.command(-0.2, 0.2);
  run(t, 3.0);
  const double truth = t.pose().yaw;
  const double expected_ratio = 2.0 * p.track_scale / (p.radius_scale_left + p.radius_scale_right);
  EXPECT_NEAR(odometry(t).second / truth, expected_ratio, 1e-6);
  EXPECT_GT(odometry(t).second - truth, 0.01);
}

TEST_F(DiffDriveTest, WheelsSpinAgainstAnObstacle) {
  MotionParameters p = noiseless();
  p.blocked_wheel_spin = 0.5;
  DiffDrive d(robot, p, {18, 10, 0}, 1);
  d.command(0.5, 0.5);
  run(d, 5.0);
  ASSERT_TRUE(d.blocked());
  const Pose2 stuck = d.pose();
  const double left = d.leftAngle(), right = d.rightAngle();
  run(d, 2.0);
  EXPECT_TRUE(d.blocked());
  EXPECT_EQ(d.pose().x, stuck.x);  // the robot does not move ...
  EXPECT_EQ(d.pose().yaw, stuck.yaw);
  EXPECT_NEAR(d.linearVelocity(), 0.0, 1e-12);
  // ... while its wheels turn at half the driven speed: the encoders and dynamos see it.
  EXPECT_NEAR((d.leftAngle() - left) * robot.wheels.radius, 0.5 * 0.5 * 2.0, 1e-3);
  EXPECT_NEAR((d.rightAngle() - right) * robot.wheels.radius, 0.5 * 0.5 * 2.0, 1e-3);
  EXPECT_NEAR(d.leftRimSpeed(), 0.25, 1e-3);
  EXPECT_GT(odometry(d).first, (d.pose().x - 18) + 0.7);  // odometry runs ahead of the truth
  // Stalling wheels instead: nothing counts.
  p.blocked_wheel_spin = 0.0;
  DiffDrive s(robot, p, {18, 10, 0}, 1);
  s.command(0.5, 0.5);
  run(s, 5.0);
  const double stalled = s.leftAngle();
  run(s, 1.0);
  EXPECT_EQ(s.leftAngle(), stalled);
}

TEST(IntegrateArc, MatchesTheCircle) {
  const Pose2 p = integrateArc({0, 0, 0}, 1.0, 1.0, M_PI);  // half a turn of radius 1
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(p.yaw), M_PI, 1e-12);
}

}  // namespace
}  // namespace robot_sim
