#include "robot_sim/robot/route_follower.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"
#include "robot_sim/robot/diff_drive.h"

namespace robot_sim {
namespace {

TEST(RouteFollower, DrivesThroughEveryWaypointAndWaits) {
  const RobotDescription robot = loadRobotDescription(testing::robotDescriptionFile());
  World world(testing::room(12.0), SurfaceParameters{}, {});
  Route route;
  route.waypoints = {{{8, 2}, 0.8, 3.0}, {{8, 8}, 0.5, 0.0}, {{2, 8}, 1.0, 0.0}};
  RouteFollowerParameters params;
  RouteFollower follower(route, params, robot.wheels.track, robot.wheels.max_speed);
  DiffDrive drive(robot, MotionParameters{}, {2, 2, 0}, 3);
  const double dt = 0.01;
  double arrived_first = -1, left_first = -1;
  std::size_t steps = 0;
  for (double t = 0; t < 120 && !follower.finished(); t += dt, ++steps) {
    if (steps % 10 == 0) {
      double l, r;
      follower.control(t, drive.pose(), l, r);
      drive.command(l, r);
    }
    drive.tick(dt, world);
    drive.integrate(dt);
    const double d1 = (drive.pose().position() - Eigen::Vector2d(8, 2)).norm();
    if (arrived_first < 0 && d1 < params.arrival_tolerance) arrived_first = t;
    if (arrived_first >= 0 && left_first < 0 && d1 > 0.3) left_first = t;
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_EQ(drive.collisions(), 0u);
  EXPECT_LT((drive.pose().position() - Eigen::Vector2d(2, 8)).norm(), 0.3);
  ASSERT_GT(arrived_first, 0);
  EXPECT_GT(left_first - arrived_first, 3.0);  // it waited there
}

TEST(RouteFollower, LoopsWhenAskedAndStopsWhenEmpty) {
  Route empty;
  RouteFollower none(empty, {}, 0.5, 1.0);
  EXPECT_TRUE(none.finished());
  double l = 1, r = 1;
  none.control(0, {}, l, r);
  EXPECT_EQ(l, 0.0);
  EXPECT_EQ(r, 0.0);

  Route loop;
  loop.loop = true;
  loop.waypoints = {{{0, 0}, 0.5, 0.0}, {{0.01, 0}, 0.5, 0.0}};
  RouteFollower follower(loop, {}, 0.5, 1.0);
  for (int i = 0; i < 10; ++i) follower.control(i, {0, 0, 0}, l, r);
  EXPECT_FALSE(follower.finished());
  EXPECT_GE(follower.laps(), 1u);
}

}  // namespace
}  // namespace robot_sim
