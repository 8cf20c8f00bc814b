#pragma once
// The exact segment-cell walk (thesis 5.3.3.2, visibility test): iterates the quadtree leaves
// whose square, grown by half_extent on each side, the segment a-b enters. Touching a cell's
// boundary does not count, so a path may run along an edge. With half_extent = 0 it is the
// plain walk, in the order the segment enters the cells; grown by the robot's half size it is
// the cells the robot's square footprint sweeps (then in near-entry order). grid_map style:
//   for (SegmentCellIterator it(tree, a, b); !it.isPastEnd(); ++it) use(*it);

#include "planner_quadtree/core/quadtree/quadtree.h"

#include <utility>

namespace planner_quadtree {

class SegmentCellIterator {
 public:
  SegmentCellIterator(const Quadtree& tree, const Vec2& a, const Vec2& b,
                      const Vec2& half_extent = Vec2::Zero());
  const QuadtreeNode& operator*() const { return tree_.node(current_); }
  const QuadtreeNode* operator->() const { return &tree_.node(current_); }
  int index() const { return current_; }
  // Where the segment enters the current (grown) cell, as a fraction of a-b in [0, 1].
  double entry() const { return entry_; }
  SegmentCellIterator& operator++();
  bool isPastEnd() const { return current_ < 0; }

 private:
  // Entry parameter of the segment into node i's grown square, or a negative number.
  double enters(int i) const;

  const Quadtree& tree_;
  Vec2 a_, d_, half_;  // in cells
  // Depth-first stack: at most three siblings wait per level (a tree of 2^16 cells a side).
  std::pair<int, double> stack_[64];
  int top_ = 0;
  int current_ = -1;
  double entry_ = 0.0;
};

}  // namespace planner_quadtree
