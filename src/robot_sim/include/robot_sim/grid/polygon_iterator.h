#pragma once
// Walks the cells whose centres lie inside a polygon (even-odd rule) or a circle, row by row,
// like grid_map's PolygonIterator and CircleIterator. Cells outside the grid are skipped.

#include <Eigen/Core>
#include <vector>

#include "robot_sim/grid/grid_geometry.h"

namespace robot_sim {

// Row-by-row scan of the cells of a box, stopping at the cells whose centre a shape contains.
template <typename Shape>
class ShapeIterator {
 public:
  ShapeIterator(const GridGeometry& geometry, Shape shape);
  const CellIndex& operator*() const { return cell_; }
  ShapeIterator& operator++();
  bool isPastEnd() const { return past_end_; }

 private:
  void advanceToInside();

  GridGeometry geometry_;
  Shape shape_;
  CellIndex cell_, min_, max_;
  bool past_end_ = false;
};

struct PolygonShape {
  std::vector<Eigen::Vector2d> vertices;
  bool valid() const { return vertices.size() >= 3; }
  void bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const;
  bool contains(const Eigen::Vector2d& p) const;
};

struct CircleShape {
  Eigen::Vector2d centre;
  double radius;
  bool valid() const { return radius >= 0.0; }
  void bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
    lo = centre - Eigen::Vector2d(radius, radius);
    hi = centre + Eigen::Vector2d(radius, radius);
  }
  bool contains(const Eigen::Vector2d& p) const {
    return (p - centre).squaredNorm() <= radius * radius;
  }
};

class PolygonIterator : public ShapeIterator<PolygonShape> {
 public:
  PolygonIterator(const GridGeometry& geometry, std::vector<Eigen::Vector2d> vertices)
      : ShapeIterator<PolygonShape>(geometry, PolygonShape{std::move(vertices)}) {}
};

class CircleIterator : public ShapeIterator<CircleShape> {
 public:
  CircleIterator(const GridGeometry& geometry, const Eigen::Vector2d& centre, double radius)
      : ShapeIterator<CircleShape>(geometry, CircleShape{centre, radius}) {}
};

extern template class ShapeIterator<PolygonShape>;
extern template class ShapeIterator<CircleShape>;

}  // namespace robot_sim
