#include "planner_quadtree/core/iterators/segment_cell_iterator.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {
namespace {
// Cells are shrunk by this much (in cells) so that touching a boundary is not entering.
constexpr double kTouch = 1e-9;
}  // namespace

SegmentCellIterator::SegmentCellIterator(const Quadtree& tree, const Vec2& a, const Vec2& b,
                                         const Vec2& half_extent)
    : tree_(tree) {
  if (tree.empty()) return;
  const double res = tree.resolution();
  a_ = (a - tree.origin()) / res;
  d_ = (b - a) / res;
  half_ = half_extent / res;
  const double t = enters(tree.root());
  if (t >= 0.0) stack_[top_++] = {tree.root(), t};
  ++*this;
}

double SegmentCellIterator::enters(int i) const {
  const QuadtreeNode& n = tree_.node(i);
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = (axis == 0 ? n.x : n.y) - half_[axis] + kTouch;
    const double hi = (axis == 0 ? n.x : n.y) + n.size() + half_[axis] - kTouch;
    const double p = a_[axis], d = d_[axis];
    if (std::abs(d) < 1e-12) {
      if (p <= lo || p >= hi) return -1.0;
      continue;
    }
    double ta = (lo - p) / d, tb = (hi - p) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return -1.0;
  }
  return t0;
}

SegmentCellIterator& SegmentCellIterator::operator++() {
  current_ = -1;
  while (top_ > 0) {
    const auto [i, t] = stack_[--top_];
    const QuadtreeNode& n = tree_.node(i);
    if (n.isLeaf()) {
      current_ = i;
      entry_ = t;
      return *this;
    }
    std::pair<int, double> hits[4];
    int count = 0;
    for (int k = 0; k < 4; ++k) {
      const double tk = enters(n.child + k);
      if (tk >= 0.0) hits[count++] = {n.child + k, tk};
    }
    // The nearest child on top of the stack: cells come out in the order the segment enters.
    for (int k = 1; k < count; ++k) {  // insertion sort, farthest first (at most four)
      for (int j = k; j > 0 && hits[j - 1].second < hits[j].second; --j) {
        std::swap(hits[j - 1], hits[j]);
      }
    }
    for (int k = 0; k < count; ++k) stack_[top_++] = hits[k];
  }
  return *this;
}

}  // namespace planner_quadtree
