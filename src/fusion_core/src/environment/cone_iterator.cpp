#include "fusion_core/environment/cone_iterator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {

namespace {

// atan2 in float, |error| < 2e-5 rad: a sensor model needs the angle to a fraction of a degree,
// and std::atan2 would be the most expensive step of a cone walk.
inline float fastAtan2(float y, float x) {
  const float ax = std::fabs(x);
  const float ay = std::fabs(y);
  const float lo = std::min(ax, ay);
  const float hi = std::max(ax, ay);
  if (hi == 0.0f) return 0.0f;
  const float a = lo / hi;
  const float s = a * a;
  float r =
      ((((-0.0117212f * s + 0.05265332f) * s - 0.11643287f) * s + 0.19354346f) * s - 0.33262347f) *
          s * a +
      0.99997726f * a;
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0.0f) r = 3.14159274f - r;
  return y < 0.0f ? -r : r;
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

bool ConeIterator::inside(double dx, double dy, double axis_x, double axis_y, double cos_half_angle,
                          double max_range_sq) {
  const double d2 = dx * dx + dy * dy;
  if (d2 > max_range_sq) return false;
  if (d2 == 0.0) return true;
  const double dot = dx * axis_x + dy * axis_y;
  const double bound = cos_half_angle * cos_half_angle * d2;
  if (cos_half_angle >= 0.0) return dot >= 0.0 && dot * dot >= bound;
  return dot >= 0.0 || dot * dot <= bound;
}

ConeIterator::ConeIterator(const GridGeometry& geometry, const SensorPose& apex, double half_angle,
                           double max_range)
    : geometry_(geometry),
      apex_x_(apex.x),
      apex_y_(apex.y),
      axis_x_(std::cos(apex.yaw)),
      axis_y_(std::sin(apex.yaw)),
      half_angle_(half_angle),
      cos_half_(std::cos(half_angle)),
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
  // Bounding box of the sector: apex, both edge ends and the circle's extreme points that lie
  // within the aperture. A centre inside the sector is inside this box, so its cell is too.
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
  box_ = geometry.boxOf(min_x, min_y, max_x, max_y);
  row_ = box_.min.y;
  if (!startRow(row_)) {
    x_ = 0;
    x_end_ = -1;
  }
  findNext();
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
    const double right = std::atan2(axis_y_, axis_x_) - half_angle_;
    const double left = right + 2.0 * half_angle_;
    const double rx = std::cos(right), ry = std::sin(right);
    const double lx = std::cos(left), ly = std::sin(left);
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
  // test in findNext() decides.
  const double inv = 1.0 / geometry_.resolution();
  const double first = std::floor((apex_x_ + lo - geometry_.originX()) * inv - 0.5) - 1.0;
  const double last = std::ceil((apex_x_ + hi - geometry_.originX()) * inv - 0.5) + 1.0;
  x_ = std::max(box_.min.x, static_cast<std::int32_t>(std::max(first, -2.0e9)));
  x_end_ = std::min(box_.max.x, static_cast<std::int32_t>(std::min(last, 2.0e9)));
  return x_ <= x_end_;
}

void ConeIterator::findNext() {
  while (true) {
    while (x_ <= x_end_) {
      const std::int32_t x = x_++;
      const double dx = geometry_.centerX(x) - apex_x_;
      if (!inside(dx, dy_, axis_x_, axis_y_, cos_half_, max_range_sq_)) continue;
      current_.index = {x, row_};
      const float fx = static_cast<float>(dx);
      const float fy = static_cast<float>(dy_);
      current_.distance = std::sqrt(fx * fx + fy * fy);
      const float along = static_cast<float>(dx * axis_x_ + dy_ * axis_y_);
      const float across = static_cast<float>(axis_x_ * dy_ - axis_y_ * dx);
      current_.off_axis_angle = fastAtan2(across, along);
      if (current_.off_axis_angle > half_angle_) current_.off_axis_angle = half_angle_;
      if (current_.off_axis_angle < -half_angle_) current_.off_axis_angle = -half_angle_;
      return;
    }
    if (row_ >= box_.max.y) {
      done_ = true;
      return;
    }
    startRow(++row_);
  }
}

}  // namespace fusion_core::environment
