#pragma once
// The simulator's grids (the true world, the a-priori map) are bounded images in the
// map_server / nav_msgs convention. The cell arithmetic is fusion_core's GridGeometry (cell
// (0, 0) has its lower-left corner at the origin; x grows with the column, y with the row), so
// the simulator and the fusion index every cell the same way; this class adds the image's
// width and height and a linear index for the simulator's dense storage.

#include <Eigen/Core>
#include <cstddef>

#include "fusion_core/environment/grid_geometry.h"

namespace robot_sim {

using CellIndex = fusion_core::environment::CellIndex;

class GridGeometry {
 public:
  GridGeometry() = default;
  // Throws std::invalid_argument for a non-positive resolution or size, or a non-finite origin.
  GridGeometry(double resolution, const Eigen::Vector2d& origin, int width, int height);

  // The unbounded geometry the fusion's maps use.
  const fusion_core::environment::GridGeometry& cells() const { return cells_; }
  double resolution() const { return cells_.resolution(); }
  Eigen::Vector2d origin() const { return {cells_.originX(), cells_.originY()}; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return static_cast<std::size_t>(width_) * height_; }

  bool contains(const CellIndex& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  // The cell that holds a point (it may lie outside the grid).
  CellIndex cellAt(const Eigen::Vector2d& p) const { return cells_.cellOf(p.x(), p.y()); }
  Eigen::Vector2d centre(const CellIndex& c) const {
    return {cells_.centerX(c.x), cells_.centerY(c.y)};
  }
  std::size_t linear(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y) * width_ + c.x;
  }
  // Position in cell units relative to the origin (the grid's own continuous coordinates).
  Eigen::Vector2d toGrid(const Eigen::Vector2d& p) const { return (p - origin()) / resolution(); }
  Eigen::Vector2d extentMax() const {
    return origin() + resolution() * Eigen::Vector2d(width_, height_);
  }

 private:
  fusion_core::environment::GridGeometry cells_{1.0};
  int width_ = 0;
  int height_ = 0;
};

}  // namespace robot_sim
