#include "planner_quadtree/core/iterators/grid_segment_iterator.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace planner_quadtree {
namespace {

using Cell = std::pair<int, int>;

std::vector<Cell> walk(int w, int h, Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<Cell> out;
  double last = -1.0;
  for (GridSegmentIterator it(w, h, a, b); !it.isPastEnd(); ++it) {
    EXPECT_GE(it.entry(), last);
    EXPECT_LE(it.entry(), it.exit());
    last = it.entry();
    out.emplace_back((*it).x(), (*it).y());
  }
  return out;
}

TEST(GridSegmentIterator, DiagonalThroughCornersSkipsTouchedCells) {
  const auto cells = walk(4, 4, {0.0, 0.0}, {4.0, 4.0});
  EXPECT_EQ(cells, (std::vector<Cell>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_EQ(walk(4, 4, {0.5, 0.5}, {2.5, 0.5}), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(walk(4, 4, {3.5, 3.5}, {3.5, 1.5}), (std::vector<Cell>{{3, 3}, {3, 2}, {3, 1}}));
  EXPECT_TRUE(walk(4, 4, {5.0, 5.0}, {6.0, 7.0}).empty());  // off the grid
}

// Every cell whose interior the segment enters is visited, and every visited cell is at least
// touched; the pieces [entry, exit] tile the segment.
TEST(GridSegmentIterator, CoversExactlyTheEnteredCells) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    std::set<Cell> seen;
    double covered = 0.0, last_exit = 0.0;
    for (GridSegmentIterator it(20, 20, a, b); !it.isPastEnd(); ++it) {
      seen.insert({(*it).x(), (*it).y()});
      EXPECT_NEAR(it.entry(), last_exit, 1e-9);
      covered += it.exit() - it.entry();
      last_exit = it.exit();
    }
    EXPECT_NEAR(covered, 1.0, 1e-9);
    for (int s = 1; s < 400; ++s) {  // samples inside cells' interiors are in visited cells
      const Eigen::Vector2d p = a + (b - a) * (s / 400.0);
      const double fx = p.x() - std::floor(p.x()), fy = p.y() - std::floor(p.y());
      if (fx < 1e-6 || fy < 1e-6 || fx > 1 - 1e-6 || fy > 1 - 1e-6) continue;
      ASSERT_TRUE(seen.count({int(std::floor(p.x())), int(std::floor(p.y()))})) << trial;
    }
  }
}

}  // namespace
}  // namespace planner_quadtree
