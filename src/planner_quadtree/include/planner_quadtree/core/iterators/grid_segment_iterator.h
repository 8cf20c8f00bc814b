#pragma once
// Walks the cells of a width x height grid (unit cells, cell (x, y) = [x, x+1] x [y, y+1])
// that cover a segment, in order (Amanatides-Woo). Crossing a cell corner steps diagonally, so
// cells the segment only touches are skipped; the visited closed cells cover the segment.
// grid_map style:  for (GridSegmentIterator it(w, h, a, b); !it.isPastEnd(); ++it) use(*it);

#include <Eigen/Core>

namespace planner_quadtree {

class GridSegmentIterator {
 public:
  // a, b in cell units; the segment is clipped to the grid.
  GridSegmentIterator(int width, int height, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  const Eigen::Vector2i& operator*() const { return cell_; }
  // Fractions of a-b where the segment enters and leaves the current cell.
  double entry() const { return t_in_; }
  double exit() const { return t_out_; }
  GridSegmentIterator& operator++();
  bool isPastEnd() const { return done_; }

 private:
  Eigen::Vector2i cell_, step_, last_;
  Eigen::Vector2d t_max_, t_delta_;
  double t_in_ = 0.0, t_out_ = 0.0, t_end_ = 0.0;
  bool done_ = true;
};

}  // namespace planner_quadtree
