#include "fusion_core/environment/cone_iterator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {

namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

CellBox ConeIterator::sectorBox(const GridGeometry& geometry, const SensorPose& apex,
                                double half_angle, double max_range) {
  // Apex, both edge ends and the circle's extreme points that lie within the aperture. A centre
  // inside the sector is inside this box, so its cell is too.
  double min_x = apex.x, max_x = apex.x, min_y = apex.y, max_y = apex.y;
  auto add = [&](double angle) {
    const double px = apex.x + max_range * std::cos(angle);
    const double py = apex.y + max_range * std::sin(angle);
    min_x = std::min(min_x, px);
    max_x = std::max(max_x, px);
    min_y = std::min(min_y, py);
    max_y = std::max(max_y, py);
  };
  add(apex.yaw - half_angle);
  add(apex.yaw + half_angle);
  for (int k = 0; k < 4; ++k) {
    const double direction = k * 0.5 * M_PI;
    if (std::fabs(wrapAngle(direction - apex.yaw)) <= half_angle) add(direction);
  }
  return geometry.boxOf(min_x, min_y, max_x, max_y);
}

ConeIterator::ConeIterator(const GridGeometry& geometry, const SensorPose& apex, double half_angle,
                           double max_range)
    : geometry_(geometry),
      resolution_(geometry.resolution()),
      origin_x_(geometry.originX()),
      apex_x_(apex.x),
      apex_y_(apex.y),
      axis_x_(std::cos(apex.yaw)),
      axis_y_(std::sin(apex.yaw)),
      axis_xf_(static_cast<float>(axis_x_)),
      axis_yf_(static_cast<float>(axis_y_)),
      half_angle_(half_angle),
      half_angle_f_(static_cast<float>(half_angle)),
      cos_half_(std::cos(half_angle)),
      right_x_(std::cos(apex.yaw - half_angle)),
      right_y_(std::sin(apex.yaw - half_angle)),
      left_x_(std::cos(apex.yaw + half_angle)),
      left_y_(std::sin(apex.yaw + half_angle)),
      max_range_(max_range),
      max_range_sq_(max_range * max_range) {
  if (!apex.finite()) throw std::invalid_argument("ConeIterator: non-finite apex pose");
  if (!(half_angle > 0.0 && half_angle <= M_PI)) {
    throw std::invalid_argument("ConeIterator: half_angle must be in (0, pi]");
  }
  if (!(max_range > 0.0) || !std::isfinite(max_range)) {
    throw std::invalid_argument("ConeIterator: max_range must be positive and finite");
  }
  if (half_angle >= M_PI) cos_half_ = -1.0;
  // Disc (pi) or convex wedge (< pi/2): a row's cells form one interval, trimmed exactly.
  exact_rows_ = half_angle < 0.5 * M_PI || half_angle >= M_PI;
  narrow_ = half_angle <= 0.25 * M_PI;
  box_ = sectorBox(geometry, apex, half_angle, max_range);
  row_ = box_.min.y - 1;
  nextRow();
}

void ConeIterator::nextRow() {
  while (row_ < box_.max.y) {
    if (!startRow(++row_)) continue;
    if (exact_rows_) {
      // Trim the one-cell margins with the exact test.
      auto in = [this](std::int32_t x) {
        return inside(origin_x_ + (x + 0.5) * resolution_ - apex_x_, dy_, axis_x_, axis_y_,
                      cos_half_, max_range_sq_);
      };
      while (x_ <= x_end_ && !in(x_)) ++x_;
      while (x_end_ >= x_ && !in(x_end_)) --x_end_;
      if (x_ > x_end_) continue;
      emit(origin_x_ + (x_ + 0.5) * resolution_ - apex_x_);
      return;
    }
    for (; x_ <= x_end_; ++x_) {
      const double dx = origin_x_ + (x_ + 0.5) * resolution_ - apex_x_;
      if (inside(dx, dy_, axis_x_, axis_y_, cos_half_, max_range_sq_)) {
        emit(dx);
        return;
      }
    }
  }
  done_ = true;
}

bool ConeIterator::startRow(std::int32_t y) {
  dy_ = geometry_.centerY(y) - apex_y_;
  const double reach_sq = max_range_sq_ - dy_ * dy_;
  if (reach_sq < 0.0) {
    x_ = 0;
    x_end_ = -1;
    return false;
  }
  const double reach = std::sqrt(reach_sq);
  double lo = -reach, hi = reach;  // dx interval of the disc
  if (half_angle_ < 0.5 * M_PI) {
    // Convex wedge: cross(e_right, v) >= 0 and cross(v, e_left) >= 0, linear in dx for this row.
    const double rx = right_x_, ry = right_y_, lx = left_x_, ly = left_y_;
    // rx*dy - ry*dx >= 0
    if (ry > 0.0) {
      hi = std::min(hi, rx * dy_ / ry);
    } else if (ry < 0.0) {
      lo = std::max(lo, rx * dy_ / ry);
    } else if (rx * dy_ < 0.0) {
      lo = 1.0, hi = -1.0;
    }
    // dx*ly - dy*lx >= 0
    if (ly > 0.0) {
      lo = std::max(lo, lx * dy_ / ly);
    } else if (ly < 0.0) {
      hi = std::min(hi, lx * dy_ / ly);
    } else if (dy_ * lx > 0.0) {
      lo = 1.0, hi = -1.0;
    }
  }
  if (lo > hi) {
    x_ = 0;
    x_end_ = -1;
    return false;
  }
  // Columns whose centres may fall in [lo, hi], one cell of margin against rounding; the exact
  // test in nextRow() trims them.
  const double inv = 1.0 / geometry_.resolution();
  const double first = std::floor((apex_x_ + lo - geometry_.originX()) * inv - 0.5) - 1.0;
  const double last = std::ceil((apex_x_ + hi - geometry_.originX()) * inv - 0.5) + 1.0;
  x_ = std::max(box_.min.x, static_cast<std::int32_t>(std::max(first, -2.0e9)));
  x_end_ = std::min(box_.max.x, static_cast<std::int32_t>(std::min(last, 2.0e9)));
  return x_ <= x_end_;
}

}  // namespace fusion_core::environment
