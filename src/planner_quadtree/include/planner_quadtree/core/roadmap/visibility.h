#pragma once
// What the roadmap may use: a robot position is free when the robot's square footprint
// overlaps no Full or Mixed cell and stays on the map; two positions see each other when the
// segment between them enters no Full or Mixed cell (eq. 5.9). With footprint visibility the
// cells are grown by half the robot's size, so the robot's square sweeps no obstacle (exact
// for the thesis's square robot); without it only the bare segment is tested, as in the
// thesis, and the robot's width is only in the node offset of eq. 5.8.

#include "planner_quadtree/core/quadtree/quadtree.h"

#include <cstdint>
#include <vector>

namespace planner_quadtree {

class Visibility {
 public:
  Visibility(const Quadtree& tree, const Vec2& robot_half_size, bool footprint_visibility);
  bool footprintFree(const Vec2& p) const;
  bool visible(const Vec2& a, const Vec2& b) const;
  // Fraction of a-b at which the robot's swept footprint first meets a blocked cell, or a
  // value above 1 when it meets none.
  double firstBlocked(const Vec2& a, const Vec2& b) const;
  // Speeds up visible() for many queries on one tree (the global roadmap): every grid cell is
  // marked clear (no grown blocked cell reaches it), inside (all of it is in a grown blocked
  // cell) or near; the walk over the grid then rejects a segment at its first inside cell,
  // skips clear cells and tests only the near stretches exactly. Costs O(cells).
  void prepareCellStates();
  const Quadtree& tree() const { return tree_; }
  const Vec2& halfSize() const { return half_; }

 private:
  bool onMap(const Vec2& p, const Vec2& half) const;
  bool walkClear(const Vec2& a, const Vec2& b, const Vec2& half) const;
  bool cellsClear(const Vec2& a, const Vec2& b) const;

  const Quadtree& tree_;
  Vec2 half_;
  Vec2 segment_half_;
  Vec2 map_min_, map_max_;
  enum CellState : std::uint8_t { kClear, kNear, kInside };
  std::vector<std::uint8_t> states_;  // empty until prepareCellStates()
};

}  // namespace planner_quadtree
