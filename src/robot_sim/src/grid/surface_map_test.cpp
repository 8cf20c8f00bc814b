#include "robot_sim/grid/surface_map.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"
#include "robot_sim/common/angles.h"

namespace robot_sim {
namespace {

TEST(SurfaceMap, WallsHaveNormalsAndCornersAreDiffuse) {
  OccupancyGrid g = testing::room(4.0);
  testing::fillBox(g, 1.5, 1.5, 2.0, 2.0);  // a box in the middle
  SurfaceMap s(g, SurfaceParameters{});
  const GridGeometry& geo = g.geometry();
  // Middle of the east wall's inner face: normal along x.
  const CellIndex east = geo.cellAt({3.92, 2.0});
  ASSERT_TRUE(g.occupied(east));
  ASSERT_FALSE(s.diffuse(east));
  EXPECT_NEAR(std::abs(std::cos(s.normalAngle(east))), 1.0, 1e-6);
  EXPECT_NEAR(s.incidence(east, {2.0, 2.0}), 0.0, 0.05);
  EXPECT_NEAR(s.incidence(east, {2.0, 0.0}), std::atan2(2.0, 1.92), 0.05);
  // Inner corner of the room and corner of the box reflect diffusely.
  EXPECT_TRUE(s.diffuse(geo.cellAt({0.12, 0.12})));
  EXPECT_TRUE(s.diffuse(geo.cellAt({1.52, 1.52})));
  // Middle of the box's south face: normal along y.
  const CellIndex south = geo.cellAt({1.75, 1.52});
  ASSERT_FALSE(s.diffuse(south));
  EXPECT_NEAR(std::abs(std::sin(s.normalAngle(south))), 1.0, 1e-6);
}

}  // namespace
}  // namespace robot_sim
