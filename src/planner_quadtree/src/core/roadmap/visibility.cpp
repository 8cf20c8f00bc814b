#include "planner_quadtree/core/roadmap/visibility.h"

#include "planner_quadtree/core/iterators/grid_segment_iterator.h"
#include "planner_quadtree/core/iterators/segment_cell_iterator.h"

#include <algorithm>

namespace planner_quadtree {

Visibility::Visibility(const Quadtree& tree, const Vec2& robot_half_size, bool footprint_visibility)
    : tree_(tree),
      half_(robot_half_size),
      segment_half_(footprint_visibility ? robot_half_size : Vec2::Zero()) {
  const OccupancyGrid& g = tree.gridGeometry();
  map_min_ = g.toWorld(0, 0);
  map_max_ = g.toWorld(g.width, g.height);
}

bool Visibility::onMap(const Vec2& p, const Vec2& half) const {
  constexpr double kTouch = 1e-9;
  return p.x() - half.x() >= map_min_.x() - kTouch && p.y() - half.y() >= map_min_.y() - kTouch &&
         p.x() + half.x() <= map_max_.x() + kTouch && p.y() + half.y() <= map_max_.y() + kTouch;
}

namespace {

// Chebyshev dilation of a bitmap by (rx, ry) cells, separable.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& in, int w, int h, int rx,
                                 int ry) {
  std::vector<std::uint8_t> rows(in.size()), out(in.size());
  std::vector<int> next(static_cast<std::size_t>(std::max(w, h)) + 1);
  constexpr int kFar = 1 << 29;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* r = &in[static_cast<std::size_t>(y) * w];
    next[w] = kFar;
    for (int x = w - 1; x >= 0; --x) next[x] = r[x] ? x : next[x + 1];
    int last = -kFar;
    for (int x = 0; x < w; ++x) {
      if (r[x]) last = x;
      rows[static_cast<std::size_t>(y) * w + x] = x - last <= rx || next[x] - x <= rx;
    }
  }
  for (int x = 0; x < w; ++x) {
    next[h] = kFar;
    for (int y = h - 1; y >= 0; --y)
      next[y] = rows[static_cast<std::size_t>(y) * w + x] ? y : next[y + 1];
    int last = -kFar;
    for (int y = 0; y < h; ++y) {
      if (rows[static_cast<std::size_t>(y) * w + x]) last = y;
      out[static_cast<std::size_t>(y) * w + x] = y - last <= ry || next[y] - y <= ry;
    }
  }
  return out;
}

}  // namespace

void Visibility::prepareCellStates() {
  const OccupancyGrid& g = tree_.gridGeometry();
  const int w = g.width, h = g.height;
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(w) * h, 0);
  tree_.forEachLeafIn(g.bounds(), [&](const QuadtreeNode& n) {
    if (!isBlocked(n.label)) return;
    const CellRect r = n.rect().intersection(g.bounds());
    for (int y = r.y0; y < r.y1; ++y) {
      std::fill_n(&blocked[static_cast<std::size_t>(y) * w + r.x0], r.x1 - r.x0, 1);
    }
  });
  // A cell lies inside the cell b grown by half when |c - b| <= half (in cells) on both axes,
  // and is clear of it when |c - b| >= 1 + half on one axis.
  const Vec2 half = segment_half_ / g.resolution;
  constexpr double kTouch = 1e-9;
  const std::vector<std::uint8_t> inside =
      dilate(blocked, w, h, static_cast<int>(std::floor(half.x() + kTouch)),
             static_cast<int>(std::floor(half.y() + kTouch)));
  const std::vector<std::uint8_t> near =
      dilate(blocked, w, h, static_cast<int>(std::ceil(half.x() - kTouch)),
             static_cast<int>(std::ceil(half.y() - kTouch)));
  states_.resize(blocked.size());
  for (std::size_t i = 0; i < states_.size(); ++i) {
    states_[i] = inside[i] ? kInside : near[i] ? kNear : kClear;
  }
}

bool Visibility::walkClear(const Vec2& a, const Vec2& b, const Vec2& half) const {
  for (SegmentCellIterator it(tree_, a, b, half); !it.isPastEnd(); ++it) {
    if (isBlocked(it->label)) return false;
  }
  return true;
}

bool Visibility::cellsClear(const Vec2& a, const Vec2& b) const {
  const OccupancyGrid& g = tree_.gridGeometry();
  const Vec2 o = tree_.origin();
  const Vec2 ca = (a - o) / g.resolution, cb = (b - o) / g.resolution;
  const Vec2 d = b - a;
  // Stretches of near cells, tested exactly only once no inside cell rejected the segment
  // (most segments are rejected, and cheaply).
  constexpr int kMaxStretches = 32;
  std::pair<double, double> stretches[kMaxStretches];
  int count = 0;
  bool overflow = false;
  double near_from = -1.0;
  auto close = [&](double to) {
    if (count < kMaxStretches) {
      stretches[count++] = {near_from, to};
    } else {
      overflow = true;
    }
    near_from = -1.0;
  };
  for (GridSegmentIterator it(g.width, g.height, ca, cb); !it.isPastEnd(); ++it) {
    const std::uint8_t s = states_[static_cast<std::size_t>((*it).y()) * g.width + (*it).x()];
    // An inside cell blocks if the segment crosses its interior (not just a corner of it).
    if (s == kInside && it.exit() - it.entry() > 1e-9) return false;
    if (s == kClear) {
      if (near_from >= 0.0) close(it.entry());
    } else if (near_from < 0.0) {
      near_from = it.entry();
    }
  }
  if (near_from >= 0.0) close(1.0);
  if (overflow) return walkClear(a, b, segment_half_);
  for (int k = 0; k < count; ++k) {
    if (!walkClear(a + d * stretches[k].first, a + d * stretches[k].second, segment_half_)) {
      return false;
    }
  }
  return true;
}

bool Visibility::footprintFree(const Vec2& p) const {
  return p.allFinite() && onMap(p, half_) && walkClear(p, p, half_);
}

bool Visibility::visible(const Vec2& a, const Vec2& b) const {
  if (!a.allFinite() || !b.allFinite()) return false;
  if (!onMap(a, segment_half_) || !onMap(b, segment_half_)) return false;
  return states_.empty() ? walkClear(a, b, segment_half_) : cellsClear(a, b);
}

double Visibility::firstBlocked(const Vec2& a, const Vec2& b) const {
  double first = 2.0;
  for (SegmentCellIterator it(tree_, a, b, half_); !it.isPastEnd(); ++it) {
    if (isBlocked(it->label)) first = std::min(first, it.entry());
  }
  return first;
}

}  // namespace planner_quadtree
