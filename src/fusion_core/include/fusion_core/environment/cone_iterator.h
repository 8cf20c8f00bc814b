// Visits every cell whose CENTRE lies inside a planar cone (a circular sector): apex at a sensor
// pose, axis along its yaw, half-angle alpha, radius max_range. A centre c is inside when
// |c - apex| <= max_range and the angle between c - apex and the axis is <= alpha (the apex's own
// cell centre, at distance 0, counts as inside when it coincides with the apex). Each cell is
// visited once, row by row, and the iterator gives its distance from the apex and its signed
// off-axis angle (counter-clockwise positive): what a sensor model needs (thesis 4.19-4.20:
// reliability f(r, theta)). This is the sonar cone; a vision scan is a fan of sectors of the same
// cone. Half-angles up to pi (a full disc) are accepted.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

#include <cmath>
#include <cstdint>

namespace fusion_core::environment {

struct ConeCell {
  CellIndex index;
  float distance = 0.0f;        // m, apex to cell centre
  float off_axis_angle = 0.0f;  // rad, signed, in [-half_angle, half_angle]
};

class ConeIterator {
 public:
  // Throws std::invalid_argument for a non-finite pose, half_angle outside (0, pi] or a
  // non-positive / non-finite max_range.
  ConeIterator(const GridGeometry& geometry, const SensorPose& apex, double half_angle,
               double max_range);

  bool isPastEnd() const { return done_; }
  const ConeCell& operator*() const { return current_; }
  const ConeCell* operator->() const { return &current_; }
  FUSION_CORE_HOT ConeIterator& operator++() {
    // Inside a row's span every cell is in the cone when the span is exact (convex cones);
    // otherwise each candidate is tested.
    while (++x_ <= x_end_) {
      const double dx = origin_x_ + (x_ + 0.5) * resolution_ - apex_x_;
      if (exact_rows_ || inside(dx, dy_, axis_x_, axis_y_, cos_half_, max_range_sq_)) {
        emit(dx);
        return *this;
      }
    }
    nextRow();
    return *this;
  }

  // Cells of the rows the cone spans: every visited cell is inside (the cone visits fewer).
  const CellBox& boundingBox() const { return box_; }
  // The same box without iterating.
  static CellBox sectorBox(const GridGeometry& geometry, const SensorPose& apex, double half_angle,
                           double max_range);

  // The membership test the iterator applies (exposed for tests and brute-force checks).
  FUSION_CORE_HOT static bool inside(double dx, double dy, double axis_x, double axis_y,
                                     double cos_half_angle, double max_range_sq) {
    const double d2 = dx * dx + dy * dy;
    if (d2 > max_range_sq) return false;
    if (d2 == 0.0) return true;
    const double dot = dx * axis_x + dy * axis_y;
    const double bound = cos_half_angle * cos_half_angle * d2;
    if (cos_half_angle >= 0.0) return dot >= 0.0 && dot * dot >= bound;
    return dot >= 0.0 || dot * dot <= bound;
  }

  // atan(a) for |a| <= 1 in float, |error| < 1.2e-5 rad (minimax polynomial, Estrin form: few
  // dependent steps, no branches). A sensor model needs the angle to a fraction of a degree, and
  // std::atan2 would be the most expensive step of a cone walk.
  FUSION_CORE_HOT static float atanUnit(float a) {
    const float s = a * a;
    const float s2 = s * s;
    return a * ((0.99986633f - 0.33030476f * s) + s2 * (0.18015920f - 0.08515620f * s) +
                s2 * s2 * 0.02084504f);
  }
  // atan2 in float with the same accuracy.
  static float fastAtan2(float y, float x) {
    const float ax = std::fabs(x), ay = std::fabs(y);
    if (ax == 0.0f && ay == 0.0f) return 0.0f;
    float r = ay <= ax ? atanUnit(ay / ax) : 1.57079637f - atanUnit(ax / ay);
    if (x < 0.0f) r = 3.14159274f - r;
    return y < 0.0f ? -r : r;
  }

 private:
  FUSION_CORE_HOT void emit(double dx) {
    current_.index = {x_, row_};
    const float fx = static_cast<float>(dx), fy = static_cast<float>(dy_);
    current_.distance = std::sqrt(fx * fx + fy * fy);
    const float along = fx * axis_xf_ + fy * axis_yf_;
    const float across = axis_xf_ * fy - axis_yf_ * fx;
    // Within 45 deg of the axis |across| <= along: no quadrant logic needed.
    const float angle =
        narrow_ ? atanUnit(along > 0.0f ? across / along : 0.0f) : fastAtan2(across, along);
    current_.off_axis_angle =
        angle > half_angle_f_ ? half_angle_f_ : (angle < -half_angle_f_ ? -half_angle_f_ : angle);
  }
  // Moves to the first cell of the next non-empty row, or past the end.
  void nextRow();
  bool startRow(std::int32_t y);

  GridGeometry geometry_;
  double resolution_, origin_x_;
  double apex_x_, apex_y_;
  double axis_x_, axis_y_;  // unit axis
  float axis_xf_, axis_yf_;
  double half_angle_;
  float half_angle_f_;
  double cos_half_;
  double right_x_, right_y_, left_x_, left_y_;  // unit edge directions (convex wedge)
  double max_range_, max_range_sq_;
  CellBox box_;
  std::int32_t row_ = 0;
  bool narrow_ = false;      // half-angle <= 45 deg
  bool exact_rows_ = false;  // convex cone: each row's [x_, x_end_] is exactly its cells
  std::int32_t x_ = 0;       // current column
  std::int32_t x_end_ = 0;   // last candidate column in the row
  double dy_ = 0.0;          // centre y - apex y of the row
  ConeCell current_;
  bool done_ = false;
};

}  // namespace fusion_core::environment
