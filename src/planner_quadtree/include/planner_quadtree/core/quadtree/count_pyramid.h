#pragma once
// Occupied and unknown cell counts of every aligned power-of-two block of the grid, so the
// quadtree labels any node in O(1) and a changed cell costs one update per level.

#include "planner_quadtree/core/map/occupancy_grid.h"

#include <cstdint>
#include <vector>

namespace planner_quadtree {

struct BlockCounts {
  std::uint32_t occupied = 0;
  std::uint32_t unknown = 0;
};

class CountPyramid {
 public:
  // classes: width x height, row-major. The square is padded to a power of two; padding
  // counts as occupied (outside the map nothing can be driven through).
  void build(const std::vector<CellClass>& classes, int width, int height);
  void change(int x, int y, CellClass before, CellClass after);
  // Counts of the block at (bx, by) of level `level` (block side 2^level cells).
  const BlockCounts& at(int level, int bx, int by) const {
    return levels_[level][static_cast<std::size_t>(by) * (side_ >> level) + bx];
  }
  int top() const { return static_cast<int>(levels_.size()) - 1; }  // the root's level
  int side() const { return side_; }

 private:
  int side_ = 0;
  std::vector<std::vector<BlockCounts>> levels_;
};

}  // namespace planner_quadtree
