#include "planner_quadtree/core/planners/path_planner.h"

#include <gtest/gtest.h>

#include "../../../benchmark/test_maps.h"

namespace planner_quadtree {
namespace {

TEST(PathPlanner, ObstacleOffThePathTriggersNoReplan) {
  test_maps::TestMap m = test_maps::emptyMap(200, 0.1);
  PathPlanner planner;
  ASSERT_EQ(planner.setMap(m.grid), "");
  ASSERT_TRUE(planner.planTo({2, 10}, {18, 10}).ok());
  m.grid.fill({100, 150, 110, 160}, 100.0f);
  const ReplanResult r = planner.mapChanged(m.grid, {100, 150, 110, 160}, {3, 10});
  EXPECT_EQ(r.action, Replan::None);
  EXPECT_EQ(planner.path().size(), 2u);
}

TEST(PathPlanner, NearObstacleLocalFarBlockGlobalNoWayFailed) {
  test_maps::TestMap m = test_maps::emptyMap(200, 0.1);
  PathPlanner planner;
  ASSERT_EQ(planner.setMap(m.grid), "");
  ASSERT_TRUE(planner.planTo({1.8, 10}, {18, 10}).ok());
  // A box 0.7 m ahead: replanned locally.
  m.grid.fill({25, 98, 27, 102}, 100.0f);
  ReplanResult r = planner.mapChanged(m.grid, {25, 98, 27, 102}, {1.8, 10});
  EXPECT_EQ(r.action, Replan::Local);
  EXPECT_EQ(planner.path().back(), Vec2(18, 10));
  // A wall with a door far ahead, beyond the window: replanned globally.
  m.grid.fill({120, 0, 122, 200}, 100.0f);
  m.grid.fill({120, 20, 122, 32}, 0.0f);
  r = planner.mapChanged(m.grid, {120, 0, 122, 200}, {1.8, 10});
  EXPECT_EQ(r.action, Replan::Global);
  ASSERT_GE(planner.path().size(), 3u);
  EXPECT_LT(planner.path()[planner.path().size() - 2].y(), 4.0);  // through the door
  // The door closes: no path at all, with the reason.
  m.grid.fill({120, 20, 122, 32}, 100.0f);
  r = planner.mapChanged(m.grid, {120, 20, 122, 32}, {1.8, 10});
  EXPECT_EQ(r.action, Replan::Failed);
  EXPECT_EQ(r.status, PlanStatus::Unreachable);
}

}  // namespace
}  // namespace planner_quadtree
