#include "planner_quadtree/core/quadtree/count_pyramid.h"

#include <algorithm>

namespace planner_quadtree {

void CountPyramid::build(const std::vector<CellClass>& classes, int width, int height) {
  side_ = 1;
  int levels = 1;
  while (side_ < std::max(width, height)) {
    side_ *= 2;
    ++levels;
  }
  levels_.assign(levels, {});
  std::vector<BlockCounts>& base = levels_[0];
  base.assign(static_cast<std::size_t>(side_) * side_, BlockCounts{1, 0});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const CellClass c = classes[static_cast<std::size_t>(y) * width + x];
      base[static_cast<std::size_t>(y) * side_ + x] = {c == CellClass::Occupied ? 1u : 0u,
                                                       c == CellClass::Unknown ? 1u : 0u};
    }
  }
  for (int level = 1; level < levels; ++level) {
    const int n = side_ >> level;
    const std::vector<BlockCounts>& below = levels_[level - 1];
    std::vector<BlockCounts>& here = levels_[level];
    here.resize(static_cast<std::size_t>(n) * n);
    for (int by = 0; by < n; ++by) {
      for (int bx = 0; bx < n; ++bx) {
        BlockCounts sum;
        for (int k = 0; k < 4; ++k) {
          const BlockCounts& c =
              below[static_cast<std::size_t>(2 * by + k / 2) * (2 * n) + 2 * bx + k % 2];
          sum.occupied += c.occupied;
          sum.unknown += c.unknown;
        }
        here[static_cast<std::size_t>(by) * n + bx] = sum;
      }
    }
  }
}

void CountPyramid::change(int x, int y, CellClass before, CellClass after) {
  const int d_occupied = (after == CellClass::Occupied) - (before == CellClass::Occupied);
  const int d_unknown = (after == CellClass::Unknown) - (before == CellClass::Unknown);
  if (d_occupied == 0 && d_unknown == 0) return;
  for (int level = 0; level <= top(); ++level) {
    const int n = side_ >> level;
    BlockCounts& c = levels_[level][static_cast<std::size_t>(y >> level) * n + (x >> level)];
    c.occupied += d_occupied;
    c.unknown += d_unknown;
  }
}

}  // namespace planner_quadtree
