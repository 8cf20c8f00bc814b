#include "fusion_core/environment/grid_geometry.h"

#include <stdexcept>
#include <string>

namespace fusion_core::environment {

GridGeometry::GridGeometry(double resolution, double origin_x, double origin_y)
    : resolution_(resolution),
      inverse_resolution_(1.0 / resolution),
      origin_x_(origin_x),
      origin_y_(origin_y) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("grid resolution must be positive and finite, got " +
                                std::to_string(resolution));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    throw std::invalid_argument("grid origin must be finite");
  }
}

}  // namespace fusion_core::environment
