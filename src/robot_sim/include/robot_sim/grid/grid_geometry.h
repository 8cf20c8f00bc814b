#pragma once
// The geometry of a 2-D grid in the map_server / nav_msgs convention: cell (0, 0) is the
// cell whose lower-left corner is the origin; x grows with the column, y with the row.

#include <Eigen/Core>
#include <cstddef>

namespace robot_sim {

struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

class GridGeometry {
 public:
  GridGeometry() = default;
  // Throws std::invalid_argument for a non-positive resolution or size.
  GridGeometry(double resolution, const Eigen::Vector2d& origin, int width, int height);

  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return static_cast<std::size_t>(width_) * height_; }

  bool contains(const CellIndex& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  // The cell that holds a point (it may lie outside the grid).
  CellIndex cellAt(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre(const CellIndex& c) const {
    return origin_ + resolution_ * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
  }
  std::size_t linear(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y) * width_ + c.x;
  }
  // Position in cell units relative to the origin (the grid's own continuous coordinates).
  Eigen::Vector2d toGrid(const Eigen::Vector2d& p) const { return (p - origin_) / resolution_; }
  Eigen::Vector2d extentMax() const {
    return origin_ + resolution_ * Eigen::Vector2d(width_, height_);
  }

 private:
  double resolution_ = 1.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
};

}  // namespace robot_sim
