#include "robot_sim/grid/grid_geometry.h"

#include <cmath>
#include <stdexcept>

namespace robot_sim {

GridGeometry::GridGeometry(double resolution, const Eigen::Vector2d& origin, int width, int height)
    : resolution_(resolution), origin_(origin), width_(width), height_(height) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("grid resolution must be positive");
  if (width <= 0 || height <= 0) throw std::invalid_argument("grid size must be positive");
  if (!origin.allFinite()) throw std::invalid_argument("grid origin must be finite");
}

CellIndex GridGeometry::cellAt(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = toGrid(p);
  return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
}

}  // namespace robot_sim
