#pragma once
// Walks the cells a segment crosses, in order from its start (Amanatides & Woo, 1987), like
// grid_map's LineIterator but exact for any start and end point, not only cell centres. The
// segment is clipped to the grid first, so every cell it yields is inside the grid.
//
// Kept apart from fusion_core's RayIterator on purpose: this is the simulator's ground truth
// (the camera's and the beacons' rays against the true world), and the fusion's vision
// evidence walks its rays with RayIterator. Were both the same code, a cell the walk skipped
// would be skipped on both sides and no test against the truth could see it.
// grid_line_iterator_test.cpp cross-checks the two walks cell by cell.
//
//   for (GridLineIterator it(geometry, from, to); !it.isPastEnd(); ++it)
//     if (grid.occupied(*it)) { hit at it.distance(); break; }

#include <Eigen/Core>

#include "robot_sim/grid/grid_geometry.h"

namespace robot_sim {

class GridLineIterator {
 public:
  GridLineIterator(const GridGeometry& geometry, const Eigen::Vector2d& from,
                   const Eigen::Vector2d& to);

  const CellIndex& operator*() const { return cell_; }
  GridLineIterator& operator++();
  bool isPastEnd() const { return past_end_; }
  // Distance (m) from `from` to the point where the segment enters the current cell.
  double distance() const { return t_ * length_; }
  double length() const { return length_; }

 private:
  GridGeometry geometry_;
  CellIndex cell_;
  CellIndex step_{0, 0};
  double t_ = 0.0;        // segment parameter at the entry of the current cell
  double t_end_ = 1.0;    // segment parameter where the clipped segment ends
  double t_max_x_ = 0.0;  // parameter of the next vertical / horizontal cell boundary
  double t_max_y_ = 0.0;
  double t_delta_x_ = 0.0;
  double t_delta_y_ = 0.0;
  double length_ = 0.0;
  bool past_end_ = false;
};

}  // namespace robot_sim
