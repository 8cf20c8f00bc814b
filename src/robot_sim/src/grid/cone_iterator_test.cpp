#include "robot_sim/grid/cone_iterator.h"

#include <gtest/gtest.h>

#include <set>

#include "robot_sim/common/angles.h"

namespace robot_sim {
namespace {

const GridGeometry kGrid(0.05, {0.0, 0.0}, 200, 200);

TEST(ConeIterator, VisitsExactlyTheCellsOfTheSectorByDistance) {
  const Eigen::Vector2d apex(5.0, 5.0);
  const double axis = degToRad(30), half = degToRad(12.5), range = 3.0;
  std::set<std::size_t> seen;
  double last = -1.0;
  for (ConeIterator it(kGrid, apex, axis, half, range); !it.isPastEnd(); ++it) {
    EXPECT_GE(it.distance(), last);
    last = it.distance();
    EXPECT_LE(std::abs(it.offAxis()), half + 1e-12);
    EXPECT_TRUE(seen.insert(kGrid.linear(*it)).second) << "cell visited twice";
  }
  // Brute force over the whole grid.
  std::size_t expected = 0;
  for (int y = 0; y < kGrid.height(); ++y)
    for (int x = 0; x < kGrid.width(); ++x) {
      const Eigen::Vector2d v = kGrid.centre({x, y}) - apex;
      if (v.norm() <= range && std::abs(wrapAngle(std::atan2(v.y(), v.x()) - axis)) <= half) {
        ++expected;
        EXPECT_TRUE(seen.count(kGrid.linear({x, y}))) << x << "," << y;
      }
    }
  EXPECT_EQ(seen.size(), expected);
  // About the sector's area in cells.
  EXPECT_NEAR(static_cast<double>(expected), half * range * range / (0.05 * 0.05), expected * 0.05);
}

TEST(ConeIterator, HandlesAxesAcrossPiAndTheGridEdge) {
  const Eigen::Vector2d apex(0.5, 5.0);
  std::size_t n = 0;
  for (ConeIterator it(kGrid, apex, kPi, degToRad(20), 2.0); !it.isPastEnd(); ++it) {
    EXPECT_TRUE(kGrid.contains(*it));
    EXPECT_LT(kGrid.centre(*it).x(), 0.5 + 1e-9);
    ++n;
  }
  EXPECT_GT(n, 0u);
}

TEST(ConeIterator, EmptyForBadArguments) {
  EXPECT_TRUE(ConeIterator(kGrid, {5, 5}, 0.0, 0.2, -1.0).isPastEnd());
  EXPECT_TRUE(ConeIterator(kGrid, {NAN, 5}, 0.0, 0.2, 1.0).isPastEnd());
}

}  // namespace
}  // namespace robot_sim
