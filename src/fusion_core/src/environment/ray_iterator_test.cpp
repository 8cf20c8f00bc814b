#include "fusion_core/environment/ray_iterator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace fusion_core::environment {
namespace {

std::vector<CellIndex> walk(const GridGeometry& g, double x0, double y0, double x1, double y1) {
  std::vector<CellIndex> cells;
  for (RayIterator it(g, x0, y0, x1, y1); !it.isPastEnd(); ++it) cells.push_back(*it);
  return cells;
}

// Does the segment cross the open interior of the cell (slab test, with a tiny margin)?
bool segmentCrossesCell(const GridGeometry& g, CellIndex c, double x0, double y0, double x1,
                        double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double lo[2] = {g.cornerX(c.x) + 1e-9, g.cornerY(c.y) + 1e-9};
  const double hi[2] = {g.cornerX(c.x + 1) - 1e-9, g.cornerY(c.y + 1) - 1e-9};
  const double p[2] = {x0, y0};
  const double d[2] = {x1 - x0, y1 - y0};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo[k] || p[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

TEST(RayIterator, HitsTheExpectedCellsOfAnAxisAlignedAndADiagonalRay) {
  const GridGeometry g(0.1);
  const std::vector<CellIndex> along_x = walk(g, 0.05, 0.05, 0.45, 0.05);
  ASSERT_EQ(along_x.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(along_x[i], (CellIndex{i, 0}));
  // A shallow line from (0.05, 0.05) to (0.35, 0.15): crosses x = 0.1, 0.2 (y = 0.0667, 0.0833)
  // before y = 0.1 (at x = 0.2), then x = 0.3.
  const std::vector<CellIndex> shallow = walk(g, 0.05, 0.05, 0.35, 0.15);
  const std::vector<CellIndex> expected{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {3, 1}};
  ASSERT_EQ(shallow.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(shallow[i], expected[i]);
  // Negative direction.
  const std::vector<CellIndex> back = walk(g, 0.05, 0.05, -0.25, 0.05);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back.back(), (CellIndex{-3, 0}));
}

TEST(RayIterator, RandomRaysVisitExactlyTheCrossedCellsOnceInOrder) {
  const GridGeometry g(0.1, 0.03, -0.07);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
    const std::vector<CellIndex> cells = walk(g, x0, y0, x1, y1);
    ASSERT_FALSE(cells.empty());
    EXPECT_EQ(cells.front(), g.cellOf(x0, y0));
    EXPECT_EQ(cells.back(), g.cellOf(x1, y1));
    std::set<std::pair<int, int>> unique;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      unique.insert({cells[i].x, cells[i].y});
      if (i > 0) {  // 4-connected steps
        EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
      }
      EXPECT_TRUE(segmentCrossesCell(g, cells[i], x0, y0, x1, y1) || i == 0 ||
                  i + 1 == cells.size())
          << "trial " << trial << " cell " << cells[i].x << "," << cells[i].y;
    }
    EXPECT_EQ(unique.size(), cells.size()) << "a cell visited twice, trial " << trial;
    // Every point sampled on the segment lies in a visited cell.
    for (int s = 0; s <= 200; ++s) {
      const double t = s / 200.0;
      const CellIndex c = g.cellOf(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
      EXPECT_TRUE(unique.count({c.x, c.y})) << "trial " << trial << " t " << t;
    }
  }
}

TEST(RayIterator, EntryAndExitDistancesTileTheSegment) {
  const GridGeometry g(0.1);
  double previous_exit = 0.0;
  RayIterator it(g, 0.01, 0.02, 0.93, 0.41);
  const double length = it.length();
  for (; !it.isPastEnd(); ++it) {
    EXPECT_NEAR(it.entryDistance(), previous_exit, 1e-9);
    EXPECT_GE(it.exitDistance(), it.entryDistance());
    previous_exit = it.exitDistance();
  }
  EXPECT_NEAR(previous_exit, length, 1e-9);
}

TEST(RayIterator, DegenerateInputs) {
  const GridGeometry g(0.1);
  EXPECT_EQ(walk(g, 0.05, 0.05, 0.05, 0.05).size(), 1u);
  EXPECT_TRUE(walk(g, NAN, 0.0, 1.0, 1.0).empty());
  EXPECT_TRUE(walk(g, 0.0, 0.0, INFINITY, 1.0).empty());
}

}  // namespace
}  // namespace fusion_core::environment
