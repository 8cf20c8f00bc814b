// Visits the cells a segment crosses, in order from its start, each once (Amanatides & Woo 1987,
// "A fast voxel traversal algorithm"), as grid_map's LineIterator but exact in world coordinates.
// For each cell it gives the distance along the segment at which the segment enters and leaves it.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

namespace fusion_core::environment {

class RayIterator {
 public:
  // Segment from (x0, y0) to (x1, y1), map frame. A non-finite end point gives an empty walk.
  // The start and end cells are always visited (a zero-length segment visits one cell).
  RayIterator(const GridGeometry& geometry, double x0, double y0, double x1, double y1);

  bool isPastEnd() const { return done_; }
  const CellIndex& operator*() const { return cell_; }
  double entryDistance() const { return t_entry_ * length_; }  // m from the start
  double exitDistance() const;                                 // m, <= length
  double length() const { return length_; }
  RayIterator& operator++();

 private:
  CellIndex cell_;
  CellIndex last_;
  int step_x_ = 0;
  int step_y_ = 0;
  double t_max_x_ = 0.0;  // parameter (0..1) at which the next x boundary is crossed
  double t_max_y_ = 0.0;
  double t_delta_x_ = 0.0;  // parameter advance per cell in x
  double t_delta_y_ = 0.0;
  double t_entry_ = 0.0;
  double length_ = 0.0;
  bool done_ = true;
};

}  // namespace fusion_core::environment
