#include "planner_quadtree/core/iterators/grid_segment_iterator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace planner_quadtree {

GridSegmentIterator::GridSegmentIterator(int width, int height, const Eigen::Vector2d& a,
                                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  // Clip to the grid's square [0, width] x [0, height].
  double t0 = 0.0, t1 = 1.0;
  const double size[2] = {static_cast<double>(width), static_cast<double>(height)};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < 0.0 || a[k] > size[k]) return;
      continue;
    }
    double ta = (0.0 - a[k]) / d[k], tb = (size[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || width <= 0 || height <= 0) return;
  // Start in the cell the segment goes into from its first point.
  const double nudge = std::min(1e-9, 0.5 * (t1 - t0));
  const Eigen::Vector2d p = a + d * (t0 + nudge);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    const int limit = k == 0 ? width - 1 : height - 1;
    cell_[k] = std::clamp(static_cast<int>(std::floor(p[k])), 0, limit);
    const Eigen::Vector2d q = a + d * t1;
    last_[k] = std::clamp(static_cast<int>(std::floor(q[k] - (d[k] > 0 ? 1e-9 : -1e-9))), 0, limit);
    if (d[k] > 0) {
      step_[k] = 1;
      t_delta_[k] = 1.0 / d[k];
      t_max_[k] = (cell_[k] + 1 - a[k]) / d[k];
    } else if (d[k] < 0) {
      step_[k] = -1;
      t_delta_[k] = -1.0 / d[k];
      t_max_[k] = (cell_[k] - a[k]) / d[k];
    } else {
      step_[k] = 0;
      t_delta_[k] = t_max_[k] = kInf;
    }
  }
  t_in_ = t0;
  t_end_ = t1;
  t_out_ = std::min({t_max_[0], t_max_[1], t_end_});
  done_ = false;
}

GridSegmentIterator& GridSegmentIterator::operator++() {
  if (done_) return *this;
  if (t_out_ >= t_end_ || (cell_ == last_)) {
    done_ = true;
    return *this;
  }
  constexpr double kSame = 1e-12;  // a corner: both axes step at once
  const double t = std::min(t_max_[0], t_max_[1]);
  for (int k = 0; k < 2; ++k) {
    if (t_max_[k] <= t + kSame) {
      cell_[k] += step_[k];
      t_max_[k] += t_delta_[k];
    }
  }
  t_in_ = t;
  t_out_ = std::min({t_max_[0], t_max_[1], t_end_});
  return *this;
}

}  // namespace planner_quadtree
