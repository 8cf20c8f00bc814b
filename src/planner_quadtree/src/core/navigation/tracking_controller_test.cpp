#include "planner_quadtree/core/navigation/tracking_controller.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

TEST(TrackingController, ErrorsOfEquations55To57) {
  // Reference heading along +y; the robot is 0.2 m behind and 0.1 m to the reference's right.
  const TrackingErrors e = trackingErrors({1.0, 1.0, M_PI / 2}, {1.1, 0.8, M_PI / 2 - 0.1});
  EXPECT_NEAR(e.heading, 0.1, 1e-12);
  EXPECT_NEAR(e.along, 0.2, 1e-12);
  EXPECT_NEAR(e.cross, 0.1, 1e-12);  // the reference lies to the robot's left
}

TEST(TrackingController, CorrectionsHaveTheRightSigns) {
  const DifferentialDriveConfig drive;
  Reference ref;
  ref.pose = {1.0, 0.1, 0.0};  // ahead and to the left
  ref.speeds = fromTwist(0.05, 0.0, drive.track);
  const WheelSpeeds w = trackingControl({}, drive, ref, {0.9, 0.0, 0.0});
  EXPECT_GT(w.v, 0.05);         // behind: speed up
  EXPECT_GT(w.w, 0.0);          // left: turn left
  ref.pose = {10.0, 0.0, 0.0};  // far ahead: the wheel speeds saturate together
  const WheelSpeeds sat = trackingControl({}, drive, ref, {0.0, 0.0, 0.0});
  EXPECT_NEAR(std::max(std::abs(sat.left), std::abs(sat.right)), drive.max_wheel_speed, 1e-12);
}

// Closed loop on a unicycle whose right wheel runs 10 % slow: the errors converge.
TEST(TrackingController, ConvergesUnderWheelMismatch) {
  const DifferentialDriveConfig drive;
  const TrackingGains gains;
  const double dt = 0.05;
  Pose2 robot{0.0, 0.3, 0.3};
  TrackingErrors e;
  for (int k = 0; k < 1200; ++k) {  // 60 s along y = 0 at 0.1 m/s
    const double t = k * dt;
    Reference ref;
    ref.pose = {0.1 * t, 0.0, 0.0};
    ref.speeds = fromTwist(0.1, 0.0, drive.track);
    const WheelSpeeds cmd = trackingControl(gains, drive, ref, robot);
    const WheelSpeeds real = fromWheels(cmd.left, 0.9 * cmd.right, drive.track);
    robot.x += real.v * std::cos(robot.theta) * dt;
    robot.y += real.v * std::sin(robot.theta) * dt;
    robot.theta = wrapAngle(robot.theta + real.w * dt);
    e = trackingErrors(ref.pose, robot);
  }
  EXPECT_LT(std::abs(e.cross), 0.03);
  EXPECT_LT(std::abs(e.along), 0.03);
  EXPECT_LT(std::abs(e.heading), 0.1);
  TrackingGains bad;
  bad.k_normal = -1;
  EXPECT_NE(validateTrackingGains(bad), "");
}

}  // namespace
}  // namespace planner_quadtree
