#include "planner_quadtree/core/iterators/segment_cell_iterator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace planner_quadtree {
namespace {

// Brute force: the grid cells whose open square (grown by h cells) meets the segment, found by
// dense sampling plus an exact slab test per cell.
bool cellEntered(double x, double y, const Vec2& a, const Vec2& b, double h) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = (axis == 0 ? x : y) - h, hi = (axis == 0 ? x : y) + 1 + h;
    if (std::abs(d[axis]) < 1e-12) {
      if (a[axis] <= lo || a[axis] >= hi) return false;
      continue;
    }
    double ta = (lo - a[axis]) / d[axis], tb = (hi - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

TEST(SegmentCellIterator, VisitsExactlyTheLeavesTheSegmentEntersInOrder) {
  OccupancyGrid g = OccupancyGrid::filled(32, 32, 1.0, 0.0f);
  std::mt19937 rng(7);
  for (int i = 0; i < 60; ++i) g.at(rng() % 32, rng() % 32) = 100.0f;
  Quadtree t;
  ASSERT_EQ(t.build(g, {}), "");
  std::uniform_real_distribution<double> u(0.0, 32.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    std::set<int> seen;
    double last = -1.0;
    for (SegmentCellIterator it(t, a, b); !it.isPastEnd(); ++it) {
      EXPECT_TRUE(seen.insert(it.index()).second);
      EXPECT_GE(it.entry(), last);
      last = it.entry();
    }
    std::set<int> want;
    for (const QuadtreeNode& n : t.leaves()) {
      bool hit = false;
      for (int y = n.y; y < n.y + n.size() && !hit; ++y) {
        for (int x = n.x; x < n.x + n.size() && !hit; ++x) hit = cellEntered(x, y, a, b, 0.0);
      }
      if (hit) want.insert(t.leafAt(n.x, n.y));
    }
    ASSERT_EQ(seen, want) << "trial " << trial;
  }
}

TEST(SegmentCellIterator, TouchingACornerOrAnEdgeIsNotEntering) {
  OccupancyGrid g = OccupancyGrid::filled(4, 4, 1.0, 0.0f);
  g.at(1, 1) = 100.0f;
  Quadtree t;
  ASSERT_EQ(t.build(g, {}), "");
  const int blocked = t.leafAt(1, 1);
  auto enters = [&](Vec2 a, Vec2 b, Vec2 h) {
    for (SegmentCellIterator it(t, a, b, h); !it.isPastEnd(); ++it) {
      if (it.index() == blocked) return true;
    }
    return false;
  };
  EXPECT_FALSE(enters({0.0, 0.0}, {1.0, 1.0}, Vec2::Zero()));  // ends on the corner
  EXPECT_FALSE(enters({0.0, 4.0}, {4.0, 0.0}, Vec2::Zero()));  // through (2,2): a corner
  EXPECT_TRUE(enters({0.0, 3.9}, {4.0, 0.0}, Vec2::Zero()));
  // Grown by half a cell: the swept square of a robot 1 cell wide.
  EXPECT_FALSE(enters({0.0, 2.5}, {4.0, 2.5}, {0.5, 0.5}));  // rides on the grown edge
  EXPECT_TRUE(enters({0.0, 2.4}, {4.0, 2.4}, {0.5, 0.5}));
  EXPECT_TRUE(enters({1.5, 2.4}, {1.5, 2.4}, {0.5, 0.5}));  // a point: its footprint
  EXPECT_FALSE(enters({1.5, 2.6}, {1.5, 2.6}, {0.5, 0.5}));
}

TEST(SegmentCellIterator, GrownCellsMatchBruteForce) {
  OccupancyGrid g = OccupancyGrid::filled(32, 32, 1.0, 0.0f);
  Quadtree t;
  ASSERT_EQ(t.build(g, {}), "");  // one free leaf over the map, padding none (32 = side)
  g.fill({10, 10, 12, 20}, 100.0f);
  ASSERT_EQ(t.update(g, {10, 10, 12, 20}), "");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 32.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    bool walked = false, brute = false;
    for (SegmentCellIterator it(t, a, b, {1.3, 1.3}); !it.isPastEnd(); ++it) {
      walked = walked || isBlocked(it->label);
    }
    for (int y = 10; y < 20; ++y) {
      for (int x = 10; x < 12; ++x) brute = brute || cellEntered(x, y, a, b, 1.3);
    }
    ASSERT_EQ(walked, brute) << "trial " << trial;
  }
}

}  // namespace
}  // namespace planner_quadtree
