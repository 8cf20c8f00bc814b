#include "planner_quadtree/core/navigation/navigator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

const std::vector<Vec2> kPath{{0, 0}, {10, 0}};

TEST(Navigator, LookAheadGrowsWithSpeed) {
  Navigator nav;
  const NavigatorCommand slow = nav.step({1, 0, 0}, 0.0, kPath, INFINITY);
  const NavigatorCommand fast = nav.step({1, 0, 0}, 0.1, kPath, INFINITY);
  EXPECT_EQ(slow.mode, NavigationMode::Following);
  EXPECT_NEAR(slow.setpoint.x, 1.3, 1e-9);  // lookahead_min
  EXPECT_NEAR(fast.setpoint.x, 1.6, 1e-9);  // + 0.1 m/s * 3 s
  EXPECT_NEAR(fast.speed_limit, 0.1, 1e-12);
}

TEST(Navigator, SlowsDownThenStopsBeforeAnObstacle) {
  Navigator nav;
  const NavigatorCommand far = nav.step({1, 0, 0}, 0.1, kPath, 5.0);
  EXPECT_EQ(far.mode, NavigationMode::Following);  // sqrt(2 * 0.05 * 4.8) > 0.1
  const NavigatorCommand near = nav.step({1, 0, 0}, 0.1, kPath, 0.25);
  EXPECT_EQ(near.mode, NavigationMode::SlowingDown);
  EXPECT_NEAR(near.speed_limit, std::sqrt(2 * 0.05 * 0.05), 1e-9);
  const NavigatorCommand stop = nav.step({1, 0, 0}, 0.05, kPath, 0.15);
  EXPECT_EQ(stop.mode, NavigationMode::Stopped);
  EXPECT_EQ(stop.speed_limit, 0.0);
}

TEST(Navigator, CorrectsADeviationAndReachesTheGoal) {
  Navigator nav;
  const NavigatorCommand c = nav.step({3, 0.5, 0}, 0.1, kPath, INFINITY);
  EXPECT_EQ(c.mode, NavigationMode::Correcting);
  EXPECT_NEAR(c.setpoint.y, 0.0, 1e-12);  // back on the path
  EXPECT_NEAR(c.setpoint.x, 3.3, 1e-9);
  EXPECT_LT(c.speed_limit, 0.1);
  EXPECT_EQ(nav.step({9.95, 0, 0}, 0.1, kPath, INFINITY).mode, NavigationMode::GoalReached);
  EXPECT_EQ(nav.step({1, 0, 0}, 0.1, {}, INFINITY).mode, NavigationMode::NoPath);
}

TEST(Navigator, LeavingTheSafetyCircleAsksForANewLocalMap) {
  Navigator nav;
  nav.newLocalMap({0, 0});
  EXPECT_FALSE(nav.step({0.5, 0, 0}, 0.1, kPath, INFINITY).leave_safety_circle);
  EXPECT_TRUE(nav.step({1.5, 0, 0}, 0.1, kPath, INFINITY).leave_safety_circle);
  nav.newLocalMap({1.5, 0});
  EXPECT_FALSE(nav.step({1.5, 0, 0}, 0.1, kPath, INFINITY).leave_safety_circle);
  NavigatorConfig bad;
  bad.max_speed = 0.0;
  EXPECT_NE(validateNavigatorConfig(bad), "");
  EXPECT_EQ(validateNavigatorConfig({}), "");
}

}  // namespace
}  // namespace planner_quadtree
