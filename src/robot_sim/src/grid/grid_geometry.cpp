#include "robot_sim/grid/grid_geometry.h"

#include <stdexcept>

namespace robot_sim {

GridGeometry::GridGeometry(double resolution, const Eigen::Vector2d& origin, int width, int height)
    : cells_(resolution, origin.x(), origin.y()), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("grid size must be positive");
}

}  // namespace robot_sim
