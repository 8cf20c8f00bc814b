#include "fusion_core/environment/ray_iterator.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace fusion_core::environment {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

RayIterator::RayIterator(const GridGeometry& geometry, double x0, double y0, double x1, double y1) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
    return;  // empty walk
  }
  cell_ = geometry.cellOf(x0, y0);
  last_ = geometry.cellOf(x1, y1);
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  length_ = std::hypot(dx, dy);
  const double res = geometry.resolution();
  // Parameter t in [0, 1] along the segment; boundaries crossed at t_max_*, every t_delta_*.
  if (dx > 0.0) {
    step_x_ = 1;
    t_max_x_ = (geometry.cornerX(cell_.x + 1) - x0) / dx;
    t_delta_x_ = res / dx;
  } else if (dx < 0.0) {
    step_x_ = -1;
    t_max_x_ = (geometry.cornerX(cell_.x) - x0) / dx;
    t_delta_x_ = -res / dx;
  } else {
    t_max_x_ = t_delta_x_ = kInfinity;
  }
  if (dy > 0.0) {
    step_y_ = 1;
    t_max_y_ = (geometry.cornerY(cell_.y + 1) - y0) / dy;
    t_delta_y_ = res / dy;
  } else if (dy < 0.0) {
    step_y_ = -1;
    t_max_y_ = (geometry.cornerY(cell_.y) - y0) / dy;
    t_delta_y_ = -res / dy;
  } else {
    t_max_y_ = t_delta_y_ = kInfinity;
  }
  done_ = false;
}

double RayIterator::exitDistance() const {
  if (cell_ == last_) return length_;
  return std::min(1.0, std::min(t_max_x_, t_max_y_)) * length_;
}

RayIterator& RayIterator::operator++() {
  if (done_) return *this;
  if (cell_ == last_) {
    done_ = true;
    return *this;
  }
  // The walk takes exactly |di| + |dj| steps: once an axis has reached the last cell's index,
  // rounding cannot make it step past it.
  const bool x_left = cell_.x != last_.x;
  const bool y_left = cell_.y != last_.y;
  const bool step_x = x_left && (!y_left || t_max_x_ <= t_max_y_);
  if (step_x) {
    t_entry_ = t_max_x_;
    cell_.x += step_x_;
    t_max_x_ += t_delta_x_;
  } else {
    t_entry_ = t_max_y_;
    cell_.y += step_y_;
    t_max_y_ += t_delta_y_;
  }
  if (t_entry_ > 1.0) t_entry_ = 1.0;
  return *this;
}

}  // namespace fusion_core::environment
