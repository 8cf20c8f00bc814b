// Visits every cell of a box of cells once, row by row (x fastest), as grid_map's
// SubmapIterator. Used for exports, forgetting, patches and any other walk over a window.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

namespace fusion_core::environment {

class WindowIterator {
 public:
  explicit WindowIterator(const CellBox& box) : box_(box), cell_(box.min), done_(box.empty()) {}

  bool isPastEnd() const { return done_; }
  const CellIndex& operator*() const { return cell_; }
  // Position inside the window (0-based column / row).
  std::int32_t column() const { return cell_.x - box_.min.x; }
  std::int32_t line() const { return cell_.y - box_.min.y; }

  WindowIterator& operator++() {
    if (++cell_.x > box_.max.x) {
      cell_.x = box_.min.x;
      if (++cell_.y > box_.max.y) done_ = true;
    }
    return *this;
  }

 private:
  CellBox box_;
  CellIndex cell_;
  bool done_;
};

}  // namespace fusion_core::environment
