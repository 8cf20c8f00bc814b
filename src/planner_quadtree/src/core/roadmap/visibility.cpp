#include "planner_quadtree/core/roadmap/visibility.h"

#include "planner_quadtree/core/iterators/segment_cell_iterator.h"

#include <algorithm>

namespace planner_quadtree {

Visibility::Visibility(const Quadtree& tree, const Vec2& robot_half_size,
                       bool footprint_visibility)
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

bool Visibility::footprintFree(const Vec2& p) const {
  if (!p.allFinite() || !onMap(p, half_)) return false;
  for (SegmentCellIterator it(tree_, p, p, half_); !it.isPastEnd(); ++it) {
    if (isBlocked(it->label)) return false;
  }
  return true;
}

bool Visibility::visible(const Vec2& a, const Vec2& b) const {
  if (!onMap(a, segment_half_) || !onMap(b, segment_half_)) return false;
  for (SegmentCellIterator it(tree_, a, b, segment_half_); !it.isPastEnd(); ++it) {
    if (isBlocked(it->label)) return false;
  }
  return true;
}

double Visibility::firstBlocked(const Vec2& a, const Vec2& b) const {
  double first = 2.0;
  for (SegmentCellIterator it(tree_, a, b, half_); !it.isPastEnd(); ++it) {
    if (isBlocked(it->label)) first = std::min(first, it.entry());
  }
  return first;
}

}  // namespace planner_quadtree
