#include "planner_quadtree/core/planners/local_planner.h"

#include <gtest/gtest.h>

#include "../../../benchmark/test_maps.h"
#include "planner_quadtree/core/planners/plan.h"

namespace planner_quadtree {
namespace {

class LocalPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    map = test_maps::emptyMap(200, 0.1);  // 20 x 20 m, free
    ASSERT_EQ(tree.build(map.grid, {}), "");
  }
  void block(const CellRect& r) {
    map.grid.fill(r, 100.0f);
    ASSERT_EQ(tree.update(map.grid, r), "");
  }
  LocalRepair repair(const std::vector<Vec2>& path) {
    return repairPath(tree, {}, {}, SearchAlgorithm::AStar, path);
  }
  test_maps::TestMap map;
  Quadtree tree;
};

TEST_F(LocalPlannerTest, ClearPathIsKept) {
  const std::vector<Vec2> path{{5, 10}, {10, 10}, {15, 10}};
  const LocalRepair r = repair(path);
  EXPECT_EQ(r.status, RepairStatus::Clear);
  EXPECT_EQ(r.path, path);
  block({120, 90, 125, 110});  // outside the window: not the local planner's business
  EXPECT_EQ(repair(path).status, RepairStatus::Clear);
}

TEST_F(LocalPlannerTest, ReplansOnlyTheStretchNearTheObstacle) {
  const std::vector<Vec2> path{{5, 10}, {5.6, 10}, {15, 10}, {15, 15}};
  block({54, 97, 58, 103});  // a 40 x 60 cm box on the path, 0.4 m ahead
  const LocalRepair r = repair(path);
  ASSERT_EQ(r.status, RepairStatus::Repaired);
  EXPECT_EQ(r.path.front(), path.front());
  EXPECT_EQ(r.path.back(), path.back());
  EXPECT_EQ(r.path[r.path.size() - 2], path[2]);  // the far nodes are kept
  EXPECT_GT(r.path.size(), path.size());
  // The repaired path goes around the box, within the window, collision free.
  const Visibility v(tree, {0.325, 0.325}, true);
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(v.visible(r.path[i - 1], r.path[i]));
  EXPECT_LT(pathLength(r.path), pathLength(path) + 1.2);  // around the 0.6 m side
}

TEST_F(LocalPlannerTest, NoLocalPathWhenTheWindowIsWalledOff) {
  block({60, 0, 63, 200});  // a wall across the map, 0.8 m ahead
  const LocalRepair r = repair({{5.2, 10}, {15, 10}});
  EXPECT_EQ(r.status, RepairStatus::NoLocalPath);
  EXPECT_EQ(repair({{5, 10}}).status, RepairStatus::Invalid);
}

}  // namespace
}  // namespace planner_quadtree
