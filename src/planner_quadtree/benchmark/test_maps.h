#pragma once
// Deterministic maps of axis-aligned rectangles on the cell grid, for the benchmark and the
// gtests: the rectangles are kept so that an exact reference can plan on them directly.

#include "planner_quadtree/core/map/occupancy_grid.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace planner_quadtree::test_maps {

struct CellBox {
  int x0, y0, x1, y1;  // cells x0 <= x < x1
};

struct TestMap {
  OccupancyGrid grid;
  std::vector<CellBox> obstacles;
};

// A small linear congruential generator: the same maps on every platform and library.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed)
      : state_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  std::uint32_t next() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::uint32_t>(state_ >> 33);
  }
  int uniform(int lo, int hi) { return lo + static_cast<int>(next() % (hi - lo + 1)); }  // [lo, hi]

 private:
  std::uint64_t state_;
};

inline void draw(TestMap& m, const CellBox& b) {
  m.obstacles.push_back(b);
  m.grid.fill({b.x0, b.y0, b.x1, b.y1}, 100.0f);
}

inline TestMap emptyMap(int cells, double resolution) {
  TestMap m;
  m.grid = OccupancyGrid::filled(cells, cells, resolution, 0.0f);
  return m;
}

// Scattered boxes 0.3..2 m a side, keeping a free disc of 1.5 m at each corner region.
inline TestMap clutteredMap(int cells, double resolution, int boxes, std::uint64_t seed) {
  TestMap m = emptyMap(cells, resolution);
  Lcg rng(seed);
  const int lo = static_cast<int>(0.3 / resolution), hi = static_cast<int>(2.0 / resolution);
  const int keep = static_cast<int>(3.0 / resolution);
  while (static_cast<int>(m.obstacles.size()) < boxes) {
    const int w = rng.uniform(lo, hi), h = rng.uniform(lo, hi);
    const int x = rng.uniform(0, cells - w), y = rng.uniform(0, cells - h);
    const bool near_start = x < keep && y < keep;
    const bool near_goal = x + w > cells - keep && y + h > cells - keep;
    if (near_start || near_goal) continue;
    draw(m, {x, y, x + w, y + h});
  }
  return m;
}

// Rooms of 5..8 m separated by 20 cm walls, each wall with a 1.2 m door at a random place,
// and furniture boxes inside the rooms.
inline TestMap officeMap(int cells, double resolution, std::uint64_t seed) {
  TestMap m = emptyMap(cells, resolution);
  Lcg rng(seed);
  const int wall = static_cast<int>(std::lround(0.2 / resolution));
  const int door = static_cast<int>(std::lround(1.2 / resolution));
  std::vector<int> xs{0}, ys{0};
  while (xs.back() < cells) xs.push_back(xs.back() + rng.uniform(50, 80) * 0.1 / resolution);
  while (ys.back() < cells) ys.push_back(ys.back() + rng.uniform(50, 80) * 0.1 / resolution);
  xs.back() = ys.back() = cells;
  // Vertical walls between columns, one segment per room with a door.
  for (std::size_t i = 1; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const int y0 = ys[j], y1 = ys[j + 1];
      const int d = rng.uniform(y0 + wall + 2, std::max(y0 + wall + 2, y1 - door - wall - 2));
      if (d > y0) draw(m, {xs[i], y0, xs[i] + wall, d});
      if (y1 > d + door) draw(m, {xs[i], d + door, xs[i] + wall, y1});
    }
  }
  for (std::size_t j = 1; j + 1 < ys.size(); ++j) {
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const int x0 = xs[i] + (i > 0 ? wall : 0), x1 = xs[i + 1];
      const int d = rng.uniform(x0 + 2, std::max(x0 + 2, x1 - door - 2));
      if (d > x0) draw(m, {x0, ys[j], d, ys[j] + wall});
      if (x1 > d + door) draw(m, {d + door, ys[j], x1, ys[j] + wall});
    }
  }
  // One desk per room, away from the doors' lines.
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const int cx = (xs[i] + xs[i + 1]) / 2, cy = (ys[j] + ys[j + 1]) / 2;
      const int w = rng.uniform(8, 16), h = rng.uniform(6, 12);
      draw(m, {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2});
    }
  }
  return m;
}

}  // namespace planner_quadtree::test_maps
