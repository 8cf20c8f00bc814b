#include "planner_quadtree/core/quadtree/quadtree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

namespace planner_quadtree {
namespace {

OccupancyGrid randomBlocks(int width, int height, int blocks, unsigned seed) {
  OccupancyGrid g = OccupancyGrid::filled(width, height, 0.1, 0.0f);
  std::mt19937 rng(seed);
  for (int b = 0; b < blocks; ++b) {
    const int x = static_cast<int>(rng() % width), y = static_cast<int>(rng() % height);
    const int w = 1 + static_cast<int>(rng() % 7), h = 1 + static_cast<int>(rng() % 7);
    g.fill({x, y, x + w, y + h}, b % 5 == 0 ? -1.0f : 100.0f);
  }
  return g;
}

using LeafKey = std::tuple<int, int, int, int>;
std::vector<LeafKey> keys(const Quadtree& t) {
  std::vector<LeafKey> k;
  for (const QuadtreeNode& n : t.leaves()) k.emplace_back(n.x, n.y, n.level, int(n.label));
  std::sort(k.begin(), k.end());
  return k;
}

// Every leaf's label agrees with its cells; the leaves tile the square.
void expectConsistent(const Quadtree& t, const OccupancyGrid& g, const QuadtreeConfig& c) {
  long area = 0;
  for (const QuadtreeNode& n : t.leaves()) {
    area += static_cast<long>(n.size()) * n.size();
    int free = 0, blocked_full = 0;
    for (int y = n.y; y < n.y + n.size(); ++y) {
      for (int x = n.x; x < n.x + n.size(); ++x) {
        const CellClass cc =
            g.contains(x, y) ? classify(g.at(x, y), g.encoding, c.thresholds) : CellClass::Occupied;
        free += cc == CellClass::Free;
        blocked_full += cc == CellClass::Occupied ||
                        (cc == CellClass::Unknown && c.thresholds.unknown_as == UnknownAs::Full);
      }
    }
    const int cells = n.size() * n.size();
    const CellLabel want = free == cells           ? CellLabel::Empty
                           : blocked_full == cells ? CellLabel::Full
                                                   : CellLabel::Mixed;
    ASSERT_EQ(n.label, want) << n.x << "," << n.y << " level " << int(n.level);
  }
  EXPECT_EQ(area, static_cast<long>(t.side()) * t.side());
}

TEST(Quadtree, LabelsMatchTheCellsAndPaddingIsFull) {
  const OccupancyGrid g = randomBlocks(50, 37, 40, 1);
  QuadtreeConfig c;
  Quadtree t;
  ASSERT_EQ(t.build(g, c), "");
  EXPECT_EQ(t.side(), 64);
  expectConsistent(t, g, c);
  EXPECT_TRUE(t.blockedAt(55, 10));  // padding
  EXPECT_TRUE(t.blockedAt(-1, 10));  // outside the tree
  EXPECT_EQ(t.node(t.leafAt(63, 63)).label, CellLabel::Full);
}

TEST(Quadtree, UniformRegionsAreNotSplitAndEqualSiblingsNeverCoexist) {
  OccupancyGrid g = OccupancyGrid::filled(64, 64, 0.1, 0.0f);
  Quadtree t;
  ASSERT_EQ(t.build(g, {}), "");
  EXPECT_EQ(t.leafCount(), 1u);
  g.fill({10, 10, 12, 11}, 100.0f);
  ASSERT_EQ(t.update(g, {10, 10, 12, 11}), "");
  EXPECT_GT(t.leafCount(), 1u);
  // Four sibling leaves with one Empty or Full label would have been one leaf.
  std::function<void(int)> check = [&](int i) {
    const QuadtreeNode& n = t.node(i);
    if (n.isLeaf()) return;
    EXPECT_EQ(n.label, CellLabel::Mixed);
    bool all_leaves = true, same = true;
    for (int k = 0; k < 4; ++k) {
      all_leaves = all_leaves && t.node(n.child + k).isLeaf();
      same = same && t.node(n.child + k).label == t.node(n.child).label;
    }
    EXPECT_FALSE(all_leaves && same && t.node(n.child).label != CellLabel::Mixed);
    for (int k = 0; k < 4; ++k) check(n.child + k);
  };
  check(t.root());
  g.fill({10, 10, 12, 11}, 0.0f);  // the obstacle leaves: everything merges back
  ASSERT_EQ(t.update(g, {10, 10, 12, 11}), "");
  EXPECT_EQ(t.leafCount(), 1u);
}

TEST(Quadtree, MixedLeavesAtTheMinimumSize) {
  OccupancyGrid g = OccupancyGrid::filled(32, 32, 0.1, 0.0f);
  g.at(5, 5) = 100.0f;
  QuadtreeConfig c;
  c.min_cell_size = 0.4;  // 4 cells
  Quadtree t;
  ASSERT_EQ(t.build(g, c), "");
  const QuadtreeNode& leaf = t.node(t.leafAt(5, 5));
  EXPECT_EQ(leaf.label, CellLabel::Mixed);
  EXPECT_EQ(leaf.size(), 4);
  expectConsistent(t, g, c);
}

TEST(Quadtree, UnknownCellsAreMixedOrFullAsConfigured) {
  OccupancyGrid g = OccupancyGrid::filled(16, 16, 0.1, 0.0f);
  g.fill({0, 0, 8, 8}, -1.0f);
  QuadtreeConfig c;
  Quadtree t;
  ASSERT_EQ(t.build(g, c), "");
  EXPECT_EQ(t.node(t.leafAt(1, 1)).label, CellLabel::Mixed);
  EXPECT_EQ(t.node(t.leafAt(1, 1)).size(), 8);  // all unknown: not split
  c.thresholds.unknown_as = UnknownAs::Full;
  ASSERT_EQ(t.build(g, c), "");
  EXPECT_EQ(t.node(t.leafAt(1, 1)).label, CellLabel::Full);
  expectConsistent(t, g, c);
}

TEST(Quadtree, IncrementalUpdateEqualsRebuild) {
  OccupancyGrid g = randomBlocks(100, 80, 60, 2);
  QuadtreeConfig c;
  c.min_cell_size = 0.2;
  Quadtree incremental;
  ASSERT_EQ(incremental.build(g, c), "");
  std::mt19937 rng(3);
  for (int round = 0; round < 30; ++round) {
    const int x = static_cast<int>(rng() % 100), y = static_cast<int>(rng() % 80);
    const CellRect r{x, y, x + 1 + static_cast<int>(rng() % 12),
                     y + 1 + static_cast<int>(rng() % 12)};
    const float values[] = {0.0f, 100.0f, -1.0f, 30.0f};
    g.fill(r, values[rng() % 4]);
    ASSERT_EQ(incremental.update(g, r), "");
    Quadtree rebuilt;
    ASSERT_EQ(rebuilt.build(g, c), "");
    ASSERT_EQ(keys(incremental), keys(rebuilt)) << "round " << round;
  }
  expectConsistent(incremental, g, c);
}

TEST(Quadtree, RefinementSplitsMixedLeavesOnlyInTheArea) {
  OccupancyGrid g = OccupancyGrid::filled(64, 64, 0.1, 0.0f);
  g.at(5, 5) = 100.0f;
  g.at(40, 40) = 100.0f;
  QuadtreeConfig c;
  c.min_cell_size = 0.8;
  c.refined_cell_size = 0.1;
  Quadtree t;
  ASSERT_EQ(t.build(g, c), "");
  EXPECT_EQ(t.node(t.leafAt(5, 5)).size(), 8);
  EXPECT_GT(t.refine({0, 0, 16, 16}), 0);
  EXPECT_EQ(t.node(t.leafAt(5, 5)).size(), 1);
  EXPECT_EQ(t.node(t.leafAt(5, 5)).label, CellLabel::Full);
  EXPECT_EQ(t.node(t.leafAt(40, 40)).size(), 8);  // outside the refined area
  // A later update keeps the refinement (the tree is still a function of grid + areas).
  g.at(6, 6) = 100.0f;
  ASSERT_EQ(t.update(g, {6, 6, 7, 7}), "");
  EXPECT_EQ(t.node(t.leafAt(6, 6)).size(), 1);
  t.clearRefinements();
  EXPECT_EQ(t.node(t.leafAt(5, 5)).size(), 8);
}

TEST(Quadtree, RefusesBadInput) {
  Quadtree t;
  OccupancyGrid g = OccupancyGrid::filled(8, 8, 0.1, 0.0f);
  QuadtreeConfig c;
  c.refined_cell_size = 0.5;
  c.min_cell_size = 0.2;
  EXPECT_NE(t.build(g, c), "");
  EXPECT_TRUE(t.empty());
  EXPECT_NE(t.update(g, {0, 0, 1, 1}), "");
  ASSERT_EQ(t.build(g, {}), "");
  OccupancyGrid other = OccupancyGrid::filled(9, 8, 0.1, 0.0f);
  EXPECT_NE(t.update(other, {0, 0, 1, 1}), "");
  g.at(0, 0) = 300.0f;
  EXPECT_NE(t.update(g, {0, 0, 1, 1}), "");
}

}  // namespace
}  // namespace planner_quadtree
