#include "robot_sim/world/world.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

MovingObstacle walker() {
  MovingObstacleSpec s;
  s.name = "walker";
  s.radius = 0.3;
  s.speed = 1.0;
  s.mode = MovingObstacleSpec::Mode::kOnce;
  s.path = {{2, 5}, {8, 5}};
  return MovingObstacle(s);
}

TEST(World, MovingObstaclesAreStampedWhereTheyAreAndClearedBehind) {
  World w(testing::room(10.0), SurfaceParameters{}, {walker()});
  const GridGeometry& g = w.geometry();
  EXPECT_TRUE(w.occupied(g.cellAt({2.0, 5.0})));
  EXPECT_EQ(w.movingObstacleAt(g.cellAt({2.0, 5.0})), 0);
  w.update(3.0);
  EXPECT_FALSE(w.occupied(g.cellAt({2.0, 5.0})));
  EXPECT_TRUE(w.occupied(g.cellAt({5.0, 5.0})));
  EXPECT_NEAR(w.obstaclePoses()[0].x, 5.0, 1e-12);
  // Walls stay walls.
  EXPECT_TRUE(w.occupied(g.cellAt({0.05, 5.0})));
  EXPECT_EQ(w.movingObstacleAt(g.cellAt({0.05, 5.0})), -1);
  EXPECT_FALSE(w.occupied(g.cellAt({-1.0, 5.0})));  // outside: free for rays
}

TEST(World, FootprintCollisions) {
  World w(testing::room(10.0), SurfaceParameters{}, {walker()});
  auto square = [](double x, double y) {
    return std::vector<Eigen::Vector2d>{
        {x - 0.3, y - 0.3}, {x + 0.3, y - 0.3}, {x + 0.3, y + 0.3}, {x - 0.3, y + 0.3}};
  };
  EXPECT_FALSE(w.collides(square(5, 2)));
  EXPECT_TRUE(w.collides(square(0.3, 2)));  // into the west wall
  EXPECT_TRUE(w.collides(square(2.4, 5)));  // into the walker
  EXPECT_TRUE(w.collides(square(-5, 2)));   // off the map
}

TEST(World, IncidenceOnWallsAndMovingObstacles) {
  World w(testing::room(10.0), SurfaceParameters{}, {walker()});
  const GridGeometry& g = w.geometry();
  bool diffuse = true;
  EXPECT_NEAR(w.incidence(g.cellAt({9.92, 5.0}), {5, 5}, diffuse), 0.0, 0.05);
  EXPECT_FALSE(diffuse);
  EXPECT_NEAR(w.incidence(g.cellAt({1.72, 5.0}), {0.5, 5.0}, diffuse), 0.0, 1e-12);
  EXPECT_FALSE(diffuse);
  EXPECT_DOUBLE_EQ(w.heightAt(g.cellAt({2.0, 5.0})), 1.7);
}

}  // namespace
}  // namespace robot_sim
