#pragma once
// Walks the cells of a circular sector (a sonar beam cone) in order of increasing distance
// from its apex. A cell belongs to the cone when its centre does. Like grid_map's iterators,
// the cells are computed when the iterator is built.
//
//   for (ConeIterator it(geometry, apex, axis, half_angle, range); !it.isPastEnd(); ++it)
//     visit(*it, it.distance(), it.offAxis());

#include <Eigen/Core>
#include <vector>

#include "robot_sim/grid/grid_geometry.h"

namespace robot_sim {

class ConeIterator {
 public:
  ConeIterator(const GridGeometry& geometry, const Eigen::Vector2d& apex, double axis,
               double half_angle, double max_range);

  const CellIndex& operator*() const { return cells_[index_].cell; }
  ConeIterator& operator++() {
    ++index_;
    return *this;
  }
  bool isPastEnd() const { return index_ >= cells_.size(); }
  // Distance (m) from the apex to the current cell's centre.
  double distance() const { return cells_[index_].distance; }
  // Angle (rad, counter-clockwise) of the current cell's centre from the axis.
  double offAxis() const { return cells_[index_].off_axis; }
  std::size_t size() const { return cells_.size(); }

 private:
  struct Entry {
    CellIndex cell;
    double distance;
    double off_axis;
  };
  std::vector<Entry> cells_;
  std::size_t index_ = 0;
};

}  // namespace robot_sim
