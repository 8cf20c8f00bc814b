#include "robot_sim/grid/polygon_iterator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_sim {
namespace {

const GridGeometry kGrid(0.05, {0.0, 0.0}, 100, 100);

TEST(PolygonIterator, CoversARotatedSquare) {
  // A 1 m square turned by 45 degrees: about 400 cells of 5 cm. The centre is off the
  // lattice so that no cell centre lies on an edge.
  const double r = std::sqrt(0.5), cx = 2.513, cy = 2.527;
  std::vector<Eigen::Vector2d> square{{cx + r, cy}, {cx, cy + r}, {cx - r, cy}, {cx, cy - r}};
  int n = 0;
  for (PolygonIterator it(kGrid, square); !it.isPastEnd(); ++it) {
    const Eigen::Vector2d c = kGrid.centre(*it) - Eigen::Vector2d(cx, cy);
    EXPECT_LE(std::abs(c.x()) + std::abs(c.y()), r + 1e-9);
    ++n;
  }
  EXPECT_NEAR(n, 400, 12);
}

TEST(PolygonIterator, SkipsCellsOutsideTheGrid) {
  std::vector<Eigen::Vector2d> box{{-1, -1}, {0.5, -1}, {0.5, 0.5}, {-1, 0.5}};
  int n = 0;
  for (PolygonIterator it(kGrid, box); !it.isPastEnd(); ++it) ++n;
  EXPECT_EQ(n, 100);  // the 10 x 10 cells of [0, 0.5]^2
  EXPECT_TRUE(PolygonIterator(kGrid, {{1, 1}, {2, 2}}).isPastEnd());
}

TEST(CircleIterator, CoversADisc) {
  int n = 0;
  for (CircleIterator it(kGrid, {2.5, 2.5}, 0.5); !it.isPastEnd(); ++it) {
    EXPECT_LE((kGrid.centre(*it) - Eigen::Vector2d(2.5, 2.5)).norm(), 0.5 + 1e-9);
    ++n;
  }
  EXPECT_NEAR(n, M_PI * 0.25 / 0.0025, 10);
}

}  // namespace
}  // namespace robot_sim
