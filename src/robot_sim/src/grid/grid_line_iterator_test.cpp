#include "robot_sim/grid/grid_line_iterator.h"

#include <gtest/gtest.h>

#include <vector>

#include "fusion_core/environment/ray_iterator.h"
#include "robot_sim/common/random_stream.h"

namespace robot_sim {
namespace {

std::vector<CellIndex> walk(const GridGeometry& g, Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<CellIndex> cells;
  for (GridLineIterator it(g, a, b); !it.isPastEnd(); ++it) cells.push_back(*it);
  return cells;
}

const GridGeometry kGrid(0.1, {0.0, 0.0}, 20, 10);

TEST(GridLineIterator, HorizontalRayVisitsEveryCellInOrder) {
  const auto cells = walk(kGrid, {0.05, 0.25}, {0.95, 0.25});
  ASSERT_EQ(cells.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(cells[i], (CellIndex{i, 2}));
}

TEST(GridLineIterator, ReportsTheEntryDistanceOfEachCell) {
  GridLineIterator it(kGrid, {0.05, 0.25}, {0.95, 0.25});
  EXPECT_DOUBLE_EQ(it.distance(), 0.0);
  ++it;
  EXPECT_NEAR(it.distance(), 0.05, 1e-12);
  ++it;
  EXPECT_NEAR(it.distance(), 0.15, 1e-12);
}

TEST(GridLineIterator, BackwardsAndDiagonalRaysAreFourConnected) {
  const auto back = walk(kGrid, {0.95, 0.25}, {0.05, 0.25});
  ASSERT_EQ(back.size(), 10u);
  EXPECT_EQ(back.front(), (CellIndex{9, 2}));
  EXPECT_EQ(back.back(), (CellIndex{0, 2}));

  const auto diag = walk(kGrid, {0.01, 0.02}, {0.57, 0.53});
  EXPECT_EQ(diag.front(), (CellIndex{0, 0}));
  EXPECT_EQ(diag.back(), (CellIndex{5, 5}));
  for (std::size_t i = 1; i < diag.size(); ++i) {
    const int dx = std::abs(diag[i].x - diag[i - 1].x), dy = std::abs(diag[i].y - diag[i - 1].y);
    EXPECT_EQ(dx + dy, 1) << "cells " << i - 1 << " and " << i << " are not neighbours";
  }
  EXPECT_EQ(diag.size(), 11u);  // 5 steps in x + 5 in y + the start
}

TEST(GridLineIterator, ClipsSegmentsToTheGrid) {
  // Starts left of the grid and ends beyond its right edge.
  const auto cells = walk(kGrid, {-1.0, 0.55}, {5.0, 0.55});
  ASSERT_EQ(cells.size(), 20u);
  EXPECT_EQ(cells.front(), (CellIndex{0, 5}));
  EXPECT_EQ(cells.back(), (CellIndex{19, 5}));
  GridLineIterator it(kGrid, {-1.0, 0.55}, {5.0, 0.55});
  EXPECT_NEAR(it.distance(), 1.0, 1e-9);  // distances stay measured from the real start
  EXPECT_TRUE(walk(kGrid, {-1.0, -1.0}, {-0.5, 3.0}).empty());
}

TEST(GridLineIterator, ZeroLengthAndNonFiniteSegments) {
  const auto one = walk(kGrid, {0.33, 0.33}, {0.33, 0.33});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], (CellIndex{3, 3}));
  EXPECT_TRUE(walk(kGrid, {NAN, 0.3}, {0.5, 0.5}).empty());
}

// The simulator's ground-truth walk and the fusion's RayIterator are separate code on purpose
// (grid_line_iterator.h); they must still agree on every cell and every entry distance, for
// segments inside the grid and for segments that leave it (where the simulator clips).
TEST(GridLineIterator, AgreesWithTheFusionsRayIterator) {
  const GridGeometry g(0.05, {-1.3, 0.7}, 120, 80);
  RandomStream random(3, "line_cross_check");
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    const bool leaves = n % 4 == 0;
    auto point = [&](bool outside) {
      const double margin = outside ? 2.0 : 0.0;
      return Eigen::Vector2d(random.uniform(-1.3 - margin, 4.7 + margin),
                             random.uniform(0.7 - margin, 4.7 + margin));
    };
    const Eigen::Vector2d a = point(false), b = point(leaves);
    std::vector<std::pair<CellIndex, double>> ours, theirs;
    for (GridLineIterator it(g, a, b); !it.isPastEnd(); ++it) ours.push_back({*it, it.distance()});
    for (fusion_core::environment::RayIterator it(g.cells(), a.x(), a.y(), b.x(), b.y());
         !it.isPastEnd(); ++it) {
      if (g.contains(*it)) theirs.push_back({*it, it.entryDistance()});
    }
    ASSERT_EQ(ours.size(), theirs.size()) << "segment " << n;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      ASSERT_EQ(ours[i].first, theirs[i].first) << "segment " << n << " cell " << i;
      ASSERT_NEAR(ours[i].second, theirs[i].second, 1e-9) << "segment " << n << " cell " << i;
    }
    compared += static_cast<int>(ours.size());
  }
  EXPECT_GT(compared, 50000);
}

}  // namespace
}  // namespace robot_sim
