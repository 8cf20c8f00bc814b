#include "robot_sim/grid/polygon_iterator.h"

#include <algorithm>

namespace robot_sim {

void PolygonShape::bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  lo = hi = vertices.front();
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

bool PolygonShape::contains(const Eigen::Vector2d& p) const {
  bool in = false;
  for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

template <typename Shape>
ShapeIterator<Shape>::ShapeIterator(const GridGeometry& geometry, Shape shape)
    : geometry_(geometry), shape_(std::move(shape)) {
  past_end_ = true;
  if (!shape_.valid()) return;
  Eigen::Vector2d lo, hi;
  shape_.bounds(lo, hi);
  if (!lo.allFinite() || !hi.allFinite()) return;
  const CellIndex a = geometry_.cellAt(lo), b = geometry_.cellAt(hi);
  min_ = {std::max(a.x, 0), std::max(a.y, 0)};
  max_ = {std::min(b.x, geometry_.width() - 1), std::min(b.y, geometry_.height() - 1)};
  if (min_.x > max_.x || min_.y > max_.y) return;
  past_end_ = false;
  cell_ = min_;
  advanceToInside();
}

template <typename Shape>
void ShapeIterator<Shape>::advanceToInside() {
  while (cell_.y <= max_.y) {
    if (shape_.contains(geometry_.centre(cell_))) return;
    if (++cell_.x > max_.x) {
      cell_.x = min_.x;
      ++cell_.y;
    }
  }
  past_end_ = true;
}

template <typename Shape>
ShapeIterator<Shape>& ShapeIterator<Shape>::operator++() {
  if (past_end_) return *this;
  if (++cell_.x > max_.x) {
    cell_.x = min_.x;
    ++cell_.y;
  }
  advanceToInside();
  return *this;
}

template class ShapeIterator<PolygonShape>;
template class ShapeIterator<CircleShape>;

}  // namespace robot_sim
