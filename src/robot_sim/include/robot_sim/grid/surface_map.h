#pragma once
// The orientation of the surfaces of a grid, for specular reflection. For every occupied cell
// that borders free space, a principal-component fit of the occupied cells around it gives
// the local wall direction; where no direction dominates (corners, edges, small posts) the
// cell reflects diffusely, as in Leonard's sonar model (corners and edges return an echo
// from anywhere in the beam, planes only near normal incidence).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot_sim/grid/occupancy_grid.h"

namespace robot_sim {

struct SurfaceParameters {
  int window_cells = 2;             // half-size of the fitting window (5 x 5 cells)
  double corner_eigen_ratio = 0.4;  // minor / major spread above which a cell is a corner
};

class SurfaceMap {
 public:
  SurfaceMap() = default;
  SurfaceMap(const OccupancyGrid& grid, const SurfaceParameters& parameters);

  bool diffuse(const CellIndex& c) const { return normal_[index(c)] != normal_[index(c)]; }
  // Angle of incidence (0 .. pi/2) of a ray arriving at cell c from `from`; 0 for diffuse cells.
  double incidence(const CellIndex& c, const Eigen::Vector2d& from) const;
  // Angle of the surface normal (either side), NaN for diffuse cells.
  double normalAngle(const CellIndex& c) const { return normal_[index(c)]; }

 private:
  std::size_t index(const CellIndex& c) const { return geometry_.linear(c); }
  GridGeometry geometry_;
  std::vector<float> normal_;  // NaN: diffuse (or not a surface cell)
};

}  // namespace robot_sim
