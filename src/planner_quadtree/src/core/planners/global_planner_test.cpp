#include "planner_quadtree/core/planners/global_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../../../benchmark/test_maps.h"

namespace planner_quadtree {
namespace {

TEST(GlobalPlanner, BadGoalsGetAReason) {
  GlobalPlanner planner;
  EXPECT_EQ(planner.plan({1, 1}, {2, 2}).status, PlanStatus::NoMap);
  test_maps::TestMap m = test_maps::emptyMap(100, 0.1);
  test_maps::draw(m, {40, 0, 42, 100});  // a wall splits the map
  test_maps::draw(m, {70, 70, 80, 80});
  ASSERT_EQ(planner.setMap(m.grid), "");
  EXPECT_EQ(planner.plan({1, 1}, {NAN, 2}).status, PlanStatus::InvalidPoint);
  EXPECT_EQ(planner.plan({1, 1}, {INFINITY, 2}).status, PlanStatus::InvalidPoint);
  EXPECT_EQ(planner.plan({-1, 1}, {2, 2}).status, PlanStatus::StartOutsideMap);
  EXPECT_EQ(planner.plan({1, 1}, {2, 12}).status, PlanStatus::GoalOutsideMap);
  EXPECT_EQ(planner.plan({1, 1}, {7.5, 7.5}).status, PlanStatus::GoalInObstacle);
  EXPECT_EQ(planner.plan({4.0, 5.0}, {2, 2}).status, PlanStatus::StartInObstacle);  // too close
  EXPECT_EQ(planner.plan({1, 1}, {0.1, 5}).status, PlanStatus::GoalInObstacle);     // map edge
  EXPECT_EQ(planner.plan({1, 1}, {8, 2}).status, PlanStatus::Unreachable);
  const Plan ok = planner.plan({1, 1}, {3, 5});
  ASSERT_TRUE(ok.ok()) << toString(ok.status);
  EXPECT_NEAR(ok.length, (Vec2(3, 5) - Vec2(1, 1)).norm(), 1e-9);
  EXPECT_STRNE(toString(PlanStatus::Unreachable), toString(PlanStatus::GoalInObstacle));
  OccupancyGrid broken = m.grid;
  broken.values.resize(3);
  EXPECT_NE(planner.setMap(broken), "");
  EXPECT_EQ(planner.plan({1, 1}, {3, 5}).status, PlanStatus::NoMap);
}

TEST(GlobalPlanner, DijkstraAndAStarAgree) {
  const test_maps::TestMap m = test_maps::clutteredMap(120, 0.1, 14, 2);
  GlobalPlannerConfig c;
  c.search = SearchAlgorithm::Dijkstra;
  GlobalPlanner dijkstra(c), astar;
  ASSERT_EQ(dijkstra.setMap(m.grid), "");
  ASSERT_EQ(astar.setMap(m.grid), "");
  const Plan a = astar.plan({1, 1}, {11, 11}), d = dijkstra.plan({1, 1}, {11, 11});
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(a.length, d.length, 1e-9);
  EXPECT_NEAR(pathLength(a.path), a.length, 1e-9);
}

TEST(GlobalPlanner, RefinementNearThePathButNotNextToTheRobot) {
  test_maps::TestMap m = test_maps::emptyMap(128, 0.1);
  test_maps::draw(m, {20, 61, 22, 63});    // a post next to the robot
  test_maps::draw(m, {90, 61, 92, 63});    // a post near the path, far away
  test_maps::draw(m, {60, 110, 62, 112});  // a post far from the path
  GlobalPlannerConfig c;
  c.quadtree.min_cell_size = 0.8;
  GlobalPlanner planner(c);
  ASSERT_EQ(planner.setMap(m.grid), "");
  const Vec2 robot(1.5, 5.5);
  const std::vector<Vec2> path{robot, {12.0, 5.5}};
  EXPECT_GT(planner.refineAlongPath(path, robot), 0);
  const Quadtree& t = planner.quadtree();
  EXPECT_EQ(t.node(t.leafAt(90, 61)).size(), 1);   // refined
  EXPECT_EQ(t.node(t.leafAt(20, 61)).size(), 8);   // within the keep radius: untouched
  EXPECT_EQ(t.node(t.leafAt(60, 110)).size(), 8);  // far from the path
}

}  // namespace
}  // namespace planner_quadtree
