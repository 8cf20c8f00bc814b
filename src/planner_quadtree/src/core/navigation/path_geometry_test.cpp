#include "planner_quadtree/core/navigation/path_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planner_quadtree {
namespace {

TEST(PathGeometry, ProjectionAndPointsAlong) {
  const std::vector<Vec2> path{{0, 0}, {2, 0}, {2, 2}};
  const PathProjection p = project(path, {2.5, 1.0});
  EXPECT_EQ(p.segment, 1u);
  EXPECT_NEAR(p.along, 3.0, 1e-12);
  EXPECT_NEAR(p.distance, 0.5, 1e-12);
  double heading = 0;
  EXPECT_TRUE(pointAlong(path, 3.5, &heading).isApprox(Vec2(2, 1.5)));
  EXPECT_NEAR(heading, M_PI / 2, 1e-12);
  EXPECT_TRUE(pointAlong(path, 10.0).isApprox(Vec2(2, 2)));
  EXPECT_TRUE(pointAlong(path, -1.0).isApprox(Vec2(0, 0)));
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
}

}  // namespace
}  // namespace planner_quadtree
