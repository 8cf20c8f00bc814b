#include "planner_quadtree/core/map/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace planner_quadtree {

CellRect CellRect::intersection(const CellRect& o) const {
  return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

OccupancyGrid OccupancyGrid::filled(int width, int height, double resolution, float value,
                                    ValueEncoding encoding) {
  OccupancyGrid g;
  g.width = width;
  g.height = height;
  g.resolution = resolution;
  g.encoding = encoding;
  g.values.assign(static_cast<std::size_t>(std::max(width, 0)) * std::max(height, 0), value);
  return g;
}

void OccupancyGrid::fill(const CellRect& rect, float value) {
  const CellRect r = rect.intersection(bounds());
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) at(x, y) = value;
  }
}

bool OccupancyGrid::containsPoint(const Vec2& p) const {
  const double cx = (p.x() - origin_x) / resolution, cy = (p.y() - origin_y) / resolution;
  return cx >= 0.0 && cy >= 0.0 && cx <= width && cy <= height;
}

bool isValidValue(float v, ValueEncoding encoding) {
  if (encoding == ValueEncoding::Percent) return v == -1.0f || (v >= 0.0f && v <= 100.0f);
  return std::isnan(v) || v < 0.0f || v <= 1.0f;
}

std::string validateGrid(const OccupancyGrid& g) {
  std::ostringstream why;
  if (!(std::isfinite(g.resolution) && g.resolution > 0.0)) {
    why << "resolution " << g.resolution << " is not a positive number";
  } else if (!std::isfinite(g.origin_x) || !std::isfinite(g.origin_y)) {
    why << "origin is not finite";
  } else if (g.width <= 0 || g.height <= 0 || g.width > (1 << 15) || g.height > (1 << 15)) {
    why << "size " << g.width << " x " << g.height << " is outside 1..32768";
  } else if (g.values.size() != static_cast<std::size_t>(g.width) * g.height) {
    why << "has " << g.values.size() << " values for " << g.width << " x " << g.height << " cells";
  } else {
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      if (!isValidValue(g.values[i], g.encoding)) {
        why << "value " << g.values[i] << " at index " << i << " is outside 0.."
            << (g.encoding == ValueEncoding::Percent ? 100 : 1) << " (or unknown)";
        break;
      }
    }
  }
  return why.str();
}

std::string validateThresholds(const OccupancyThresholds& t) {
  if (!(t.occupied >= 0.0 && t.occupied < 1.0)) return "occupied threshold must be in [0, 1)";
  if (!(t.free >= 0.0 && t.free <= t.occupied)) return "free threshold must be in [0, occupied]";
  return {};
}

CellClass classify(float value, ValueEncoding encoding, const OccupancyThresholds& t) {
  double p;
  if (encoding == ValueEncoding::Percent) {
    if (value < 0.0f) return CellClass::Unknown;
    p = value / 100.0;
  } else {
    if (std::isnan(value) || value < 0.0f) return CellClass::Unknown;
    p = value;
  }
  if (p > t.occupied) return CellClass::Occupied;
  if (p <= t.free) return CellClass::Free;
  return CellClass::Unknown;
}

}  // namespace planner_quadtree
