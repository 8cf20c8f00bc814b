#pragma once
// The two sides of the benchmark's comparison, written independently of the quadtree:
// - ExactVisibility: the exact shortest path of the square robot among the map's rectangles,
//   a visibility graph over every rectangle vertex offset by half the robot's size (eq. 5.8),
//   each edge tested against every rectangle grown by that half size.
// - GridAStar: 8-connected A* (octile heuristic) on the cell grid, the robot's footprint
//   centred on a cell centre; the grid is inflated by the footprint first.

#include "test_maps.h"

#include "planner_quadtree/core/search/astar.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace planner_quadtree::reference {

struct Box {
  Vec2 lo, hi;
};

// Does a-b enter the open box?
inline bool entersOpen(const Box& b, const Vec2& a, const Vec2& c) {
  constexpr double kTouch = 1e-9;
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = c - a;
  for (int k = 0; k < 2; ++k) {
    const double lo = b.lo[k] + kTouch, hi = b.hi[k] - kTouch;
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] <= lo || a[k] >= hi) return false;
      continue;
    }
    double ta = (lo - a[k]) / d[k], tb = (hi - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

class ExactVisibility {
 public:
  ExactVisibility(const test_maps::TestMap& map, const Vec2& half) : half_(half) {
    const OccupancyGrid& g = map.grid;
    map_lo_ = g.toWorld(0, 0);
    map_hi_ = g.toWorld(g.width, g.height);
    for (const test_maps::CellBox& c : map.obstacles) {
      const Box b{g.toWorld(c.x0, c.y0), g.toWorld(c.x1, c.y1)};
      grown_.push_back({b.lo - half, b.hi + half});
    }
    for (const Box& b : grown_) {
      for (int k = 0; k < 4; ++k) {
        const Vec2 p(k % 2 ? b.hi.x() : b.lo.x(), k / 2 ? b.hi.y() : b.lo.y());
        if (free(p)) points_.push_back(p);
      }
    }
  }
  bool free(const Vec2& p) const {
    constexpr double kTouch = 1e-9;
    if (p.x() - half_.x() < map_lo_.x() - kTouch || p.y() - half_.y() < map_lo_.y() - kTouch ||
        p.x() + half_.x() > map_hi_.x() + kTouch || p.y() + half_.y() > map_hi_.y() + kTouch) {
      return false;
    }
    for (const Box& b : grown_) {
      if (entersOpen(b, p, p)) return false;
    }
    return true;
  }
  bool visible(const Vec2& a, const Vec2& b) const {
    for (const Box& g : grown_) {
      if (entersOpen(g, a, b)) return false;
    }
    return true;
  }
  // Shortest path length, or infinity.
  double shortest(const Vec2& start, const Vec2& goal) const {
    std::vector<Vec2> p = points_;
    p.push_back(start);
    p.push_back(goal);
    WeightedGraph graph(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (visible(p[i], p[j])) graph.addEdge(i, j, (p[i] - p[j]).norm());
      }
    }
    const ShortestPath sp = astar(graph, p, p.size() - 2, p.size() - 1);
    return sp.found ? sp.cost : std::numeric_limits<double>::infinity();
  }
  std::size_t vertexCount() const { return points_.size(); }

 private:
  Vec2 half_, map_lo_, map_hi_;
  std::vector<Box> grown_;
  std::vector<Vec2> points_;
};

class GridAStar {
 public:
  // Marks the cells whose centred footprint overlaps an occupied cell or leaves the map.
  void inflate(const OccupancyGrid& g, const Vec2& half) {
    w_ = g.width;
    h_ = g.height;
    res_ = g.resolution;
    origin_ = g.toWorld(0, 0);
    // Cells within r of a centre (open footprint): |offset| * res < half + res / 2.
    const int rx = static_cast<int>(std::ceil(half.x() / res_ + 0.5 - 1e-9)) - 1;
    const int ry = static_cast<int>(std::ceil(half.y() / res_ + 0.5 - 1e-9)) - 1;
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(w_) * h_, 0);
    blocked_.assign(rows.size(), 0);
    // Separable dilation: along x, then along y; the map's outside counts as occupied.
    for (int y = 0; y < h_; ++y) {
      int last = -1000000;  // last occupied x
      std::vector<int> next(w_ + 1, 1000000);
      for (int x = w_ - 1; x >= 0; --x) next[x] = g.at(x, y) > 64.0f ? x : next[x + 1];
      for (int x = 0; x < w_; ++x) {
        if (g.at(x, y) > 64.0f) last = x;
        rows[y * w_ + x] = (x - last <= rx || next[x] - x <= rx || x < rx || x >= w_ - rx);
      }
    }
    for (int x = 0; x < w_; ++x) {
      int last = -1000000;
      std::vector<int> next(h_ + 1, 1000000);
      for (int y = h_ - 1; y >= 0; --y) next[y] = rows[y * w_ + x] ? y : next[y + 1];
      for (int y = 0; y < h_; ++y) {
        if (rows[y * w_ + x]) last = y;
        blocked_[y * w_ + x] = (y - last <= ry || next[y] - y <= ry || y < ry || y >= h_ - ry);
      }
    }
  }
  // Path length between the cell centres nearest to start and goal, or infinity.
  double shortest(const Vec2& start, const Vec2& goal) {
    const int sx = cell(start.x() - origin_.x()), sy = cell(start.y() - origin_.y());
    const int gx = cell(goal.x() - origin_.x()), gy = cell(goal.y() - origin_.y());
    const double inf = std::numeric_limits<double>::infinity();
    if (!inside(sx, sy) || !inside(gx, gy) || blocked_[sy * w_ + sx] || blocked_[gy * w_ + gx]) {
      return inf;
    }
    g_.assign(blocked_.size(), inf);
    closed_.assign(blocked_.size(), 0);
    auto octile = [&](int x, int y) {
      const int dx = std::abs(x - gx), dy = std::abs(y - gy);
      return (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy)) * res_;
    };
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int s = sy * w_ + sx, t = gy * w_ + gx;
    g_[s] = 0.0;
    open.push({octile(sx, sy), s});
    static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const int c = open.top().second;
      open.pop();
      if (closed_[c]) continue;
      closed_[c] = 1;
      if (c == t) return g_[t];
      const int cx = c % w_, cy = c / w_;
      for (int k = 0; k < 8; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (!inside(nx, ny) || blocked_[ny * w_ + nx]) continue;
        // A diagonal step may not cut between two blocked cells.
        if (k >= 4 && (blocked_[cy * w_ + nx] || blocked_[ny * w_ + cx])) continue;
        const int n = ny * w_ + nx;
        const double cost = g_[c] + (k < 4 ? res_ : std::sqrt(2.0) * res_);
        if (cost < g_[n]) {
          g_[n] = cost;
          open.push({cost + octile(nx, ny), n});
        }
      }
    }
    return inf;
  }

 private:
  int cell(double m) const { return static_cast<int>(std::floor(m / res_)); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }
  int w_ = 0, h_ = 0;
  double res_ = 0.1;
  Vec2 origin_ = Vec2::Zero();
  std::vector<std::uint8_t> blocked_, closed_;
  std::vector<double> g_;
};

}  // namespace planner_quadtree::reference
