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
  ConeIterator& operator++() {
    findNext();
    return *this;
  }

  // Cells of the rows the cone spans: a bound for buffers (the cone visits fewer).
  const CellBox& boundingBox() const { return box_; }

  // The membership test the iterator applies (exposed for tests and brute-force checks).
  static bool inside(double dx, double dy, double axis_x, double axis_y, double cos_half_angle,
                     double max_range_sq);

 private:
  void findNext();
  bool startRow(std::int32_t y);

  GridGeometry geometry_;
  double apex_x_, apex_y_;
  double axis_x_, axis_y_;  // unit axis
  double half_angle_;
  double cos_half_;
  double max_range_, max_range_sq_;
  CellBox box_;
  std::int32_t row_ = 0;
  std::int32_t x_ = 0;      // next candidate column in the row
  std::int32_t x_end_ = 0;  // last candidate column in the row
  double dy_ = 0.0;         // centre y - apex y of the row
  ConeCell current_;
  bool done_ = false;
};

}  // namespace fusion_core::environment
