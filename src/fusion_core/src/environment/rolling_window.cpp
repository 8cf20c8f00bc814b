#include "fusion_core/environment/rolling_window.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

void RollingWindowParams::validate(const std::string& where) const {
  if (!(size_m > 0.0) || !std::isfinite(size_m) || size_m > 1000.0) {
    throw std::invalid_argument(where + "size_m must be in (0, 1000] m, got " +
                                std::to_string(size_m));
  }
}

RollingWindow::RollingWindow(const GridGeometry& geometry, const RollingWindowParams& params)
    : geometry_(geometry) {
  params.validate("rolling window: ");
  const auto n = static_cast<std::int32_t>(std::lround(params.size_m / geometry.resolution()));
  cells_ = n % 2 == 1 ? n : n + 1;  // odd: the robot's cell in the middle
}

CellBox RollingWindow::around(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return CellBox{};
  const CellIndex centre = geometry_.cellOf(x, y);
  const std::int32_t half = cells_ / 2;
  return CellBox::of({centre.x - half, centre.y - half}, {centre.x + half, centre.y + half});
}

bool RollingWindow::exportAround(const GlobalMap& map, double x, double y, OccupancyExportMode mode,
                                 OccupancyRaster& out) const {
  const CellBox box = around(x, y);
  out.resolution = geometry_.resolution();
  if (box.empty()) {
    out.width = out.height = 0;
    out.data.clear();
    return false;
  }
  out.width = out.height = cells_;
  out.first_cell = box.min;
  out.origin_x = geometry_.cornerX(box.min.x);
  out.origin_y = geometry_.cornerY(box.min.y);
  out.data.assign(static_cast<std::size_t>(cells_) * static_cast<std::size_t>(cells_),
                  OccupancyRaster::kUnknown);
  // The stored part, copied row by row into its place.
  const CellBox stored = box.intersection(map.bounds());
  if (stored.empty()) return true;
  OccupancyRaster part;
  map.exportOccupancy(stored, part, mode);
  for (std::int32_t row = 0; row < part.height; ++row) {
    const std::size_t to = static_cast<std::size_t>(stored.min.y - box.min.y + row) * cells_ +
                           static_cast<std::size_t>(stored.min.x - box.min.x);
    const std::size_t from = static_cast<std::size_t>(row) * static_cast<std::size_t>(part.width);
    std::copy(part.data.begin() + from, part.data.begin() + from + part.width,
              out.data.begin() + to);
  }
  return true;
}

}  // namespace fusion_core::environment
