#include "robot_sim/grid/cone_iterator.h"

#include <algorithm>
#include <cmath>

#include "robot_sim/common/angles.h"

namespace robot_sim {

ConeIterator::ConeIterator(const GridGeometry& geometry, const Eigen::Vector2d& apex, double axis,
                           double half_angle, double max_range) {
  if (!(max_range > 0.0) || !(half_angle >= 0.0) || !apex.allFinite() || !std::isfinite(axis))
    return;
  half_angle = std::min(half_angle, kPi);
  // Bounding box of the sector: the apex, the two edge ends and the arc's extreme points.
  Eigen::Vector2d lo = apex, hi = apex;
  auto extend = [&](double angle) {
    const Eigen::Vector2d p = apex + max_range * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  extend(axis - half_angle);
  extend(axis + half_angle);
  for (int k = 0; k < 4; ++k) {
    const double a = k * kPi / 2.0;
    if (std::abs(wrapAngle(a - axis)) <= half_angle) extend(a);
  }
  const CellIndex c0 = geometry.cellAt(lo), c1 = geometry.cellAt(hi);
  const int x0 = std::max(c0.x, 0), y0 = std::max(c0.y, 0);
  const int x1 = std::min(c1.x, geometry.width() - 1), y1 = std::min(c1.y, geometry.height() - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const CellIndex c{x, y};
      const Eigen::Vector2d v = geometry.centre(c) - apex;
      const double d = v.norm();
      if (d > max_range) continue;
      const double off = d > 0.0 ? wrapAngle(std::atan2(v.y(), v.x()) - axis) : 0.0;
      if (std::abs(off) > half_angle) continue;
      cells_.push_back({c, d, off});
    }
  }
  // Row-major generation then a stable sort keeps the order deterministic for equal distances.
  std::stable_sort(cells_.begin(), cells_.end(),
                   [](const Entry& a, const Entry& b) { return a.distance < b.distance; });
}

}  // namespace robot_sim
