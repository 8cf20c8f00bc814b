#include "robot_sim/grid/grid_line_iterator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robot_sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Liang-Barsky clip of g0 + t (g1 - g0), t in [0, 1], to [0, w] x [0, h] (grid units).
bool clip(const Eigen::Vector2d& g0, const Eigen::Vector2d& d, double w, double h, double& t0,
          double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {g0.x(), w - g0.x(), g0.y(), h - g0.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
  }
  return t0 <= t1;
}

}  // namespace

GridLineIterator::GridLineIterator(const GridGeometry& geometry, const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to)
    : geometry_(geometry) {
  length_ = (to - from).norm();
  const Eigen::Vector2d g0 = geometry.toGrid(from);
  const Eigen::Vector2d d = geometry.toGrid(to) - g0;
  if (!g0.allFinite() || !d.allFinite() ||
      !clip(g0, d, geometry.width(), geometry.height(), t_, t_end_)) {
    past_end_ = true;
    return;
  }
  // Start from a point nudged inside the clipped segment so that floor() picks the cell the
  // segment actually enters, not a neighbour it only touches.
  const double t_probe = t_end_ > t_ ? t_ + 1e-9 * (t_end_ - t_) : t_;
  const Eigen::Vector2d start = g0 + t_probe * d;
  cell_ = {std::clamp(static_cast<int>(std::floor(start.x())), 0, geometry.width() - 1),
           std::clamp(static_cast<int>(std::floor(start.y())), 0, geometry.height() - 1)};
  step_ = {d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0), d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0)};
  t_delta_x_ = step_.x != 0 ? 1.0 / std::abs(d.x()) : kInf;
  t_delta_y_ = step_.y != 0 ? 1.0 / std::abs(d.y()) : kInf;
  t_max_x_ = step_.x > 0   ? (cell_.x + 1 - g0.x()) / d.x()
             : step_.x < 0 ? (cell_.x - g0.x()) / d.x()
                           : kInf;
  t_max_y_ = step_.y > 0   ? (cell_.y + 1 - g0.y()) / d.y()
             : step_.y < 0 ? (cell_.y - g0.y()) / d.y()
                           : kInf;
}

GridLineIterator& GridLineIterator::operator++() {
  if (past_end_) return *this;
  if (t_max_x_ < t_max_y_) {
    t_ = t_max_x_;
    t_max_x_ += t_delta_x_;
    cell_.x += step_.x;
  } else {
    t_ = t_max_y_;
    t_max_y_ += t_delta_y_;
    cell_.y += step_.y;
  }
  if (t_ >= t_end_ || !geometry_.contains(cell_)) past_end_ = true;
  return *this;
}

}  // namespace robot_sim
