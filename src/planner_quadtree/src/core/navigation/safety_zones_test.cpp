#include "planner_quadtree/core/navigation/safety_zones.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../../../benchmark/test_maps.h"

namespace planner_quadtree {
namespace {

TEST(SafetyZones, CircleAndCorridor) {
  SafetyZones z;
  z.recentre({1, 1});
  EXPECT_TRUE(z.insideCircle({1.5, 1.5}));
  EXPECT_FALSE(z.insideCircle({2.1, 1.0}));
  const std::vector<Vec2> path{{0, 0}, {4, 0}};
  EXPECT_TRUE(z.insideCorridor(path, {2, 0.1}));
  EXPECT_FALSE(z.insideCorridor(path, {2, 0.2}));
  SafetyZonesConfig bad;
  bad.safety_radius = -1;
  EXPECT_NE(validateSafetyZonesConfig(bad), "");
}

TEST(SafetyZones, ObstacleDistanceAlongThePath) {
  test_maps::TestMap m = test_maps::emptyMap(100, 0.1);
  test_maps::draw(m, {60, 45, 62, 55});  // x from 6 m
  Quadtree t;
  ASSERT_EQ(t.build(m.grid, {}), "");
  const Visibility v(t, {0.325, 0.325}, true);
  const std::vector<Vec2> path{{1, 5}, {3, 5}, {9, 5}};
  // The robot's front reaches x = 6 when its centre is at 5.675: 4.675 m along the path.
  EXPECT_NEAR(obstacleDistanceAlong(v, path, 0.0, 10.0), 4.675, 1e-6);
  EXPECT_NEAR(obstacleDistanceAlong(v, path, 1.0, 10.0), 3.675, 1e-6);
  EXPECT_TRUE(std::isinf(obstacleDistanceAlong(v, path, 0.0, 3.0)));  // beyond the horizon
}

}  // namespace
}  // namespace planner_quadtree
