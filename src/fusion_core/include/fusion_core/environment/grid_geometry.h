// Geometry of the environment maps (thesis chapter 4, 10 cm cells in Ch. 6): a planar grid of
// square cells in the map frame. Cells have GLOBAL integer coordinates: cell (i, j) covers
// [origin_x + i*resolution, origin_x + (i+1)*resolution) x [the same in y]. The origin is fixed at
// construction, so a cell keeps its index while the stored area grows in any direction; every map
// (local, global, prior) built on the same geometry agrees on indices.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

// The per-cell steps of the map hot paths (cone walk, evidence, accumulation) must be inlined
// into the walk; GCC otherwise keeps some of them as calls.
#if defined(__GNUC__)
#define FUSION_CORE_HOT inline __attribute__((always_inline))
#define FUSION_CORE_HOT_LAMBDA __attribute__((always_inline))
#else
#define FUSION_CORE_HOT inline
#define FUSION_CORE_HOT_LAMBDA
#endif

namespace fusion_core::environment {

struct CellIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend bool operator==(const CellIndex& a, const CellIndex& b) {
    return a.x == b.x && a.y == b.y;
  }
  friend bool operator!=(const CellIndex& a, const CellIndex& b) { return !(a == b); }
};

// An axis-aligned box of cells, bounds INCLUSIVE. Empty when min > max (the default).
struct CellBox {
  CellIndex min{std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max()};
  CellIndex max{std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min()};

  static CellBox of(CellIndex a, CellIndex b) {
    CellBox box;
    box.include(a);
    box.include(b);
    return box;
  }
  bool empty() const { return min.x > max.x || min.y > max.y; }
  std::int64_t width() const { return empty() ? 0 : std::int64_t{max.x} - min.x + 1; }
  std::int64_t height() const { return empty() ? 0 : std::int64_t{max.y} - min.y + 1; }
  std::int64_t cellCount() const { return width() * height(); }
  bool contains(CellIndex c) const {
    return c.x >= min.x && c.x <= max.x && c.y >= min.y && c.y <= max.y;
  }
  void include(CellIndex c) {
    min.x = std::min(min.x, c.x);
    min.y = std::min(min.y, c.y);
    max.x = std::max(max.x, c.x);
    max.y = std::max(max.y, c.y);
  }
  void include(const CellBox& other) {
    if (other.empty()) return;
    include(other.min);
    include(other.max);
  }
  CellBox intersection(const CellBox& other) const {
    CellBox box;
    box.min = {std::max(min.x, other.min.x), std::max(min.y, other.min.y)};
    box.max = {std::min(max.x, other.max.x), std::min(max.y, other.max.y)};
    return box;
  }
  friend bool operator==(const CellBox& a, const CellBox& b) {
    return (a.empty() && b.empty()) || (a.min == b.min && a.max == b.max);
  }
  friend bool operator!=(const CellBox& a, const CellBox& b) { return !(a == b); }
};

// Cells a map may store: |index| <= extent on both axes, a guard against readings from absurd
// poses (a bad transform) that would otherwise grow the storage without bound.
inline CellBox extentBox(std::int32_t extent) {
  return CellBox::of({-extent, -extent}, {extent, extent});
}

// A sensor's pose in the map frame (m, rad; yaw counter-clockwise from the map x axis).
struct SensorPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  bool finite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }
};

class GridGeometry {
 public:
  // resolution: cell side in m (> 0); origin: world position of the corner of cell (0, 0).
  // Throws std::invalid_argument for a non-positive or non-finite value.
  explicit GridGeometry(double resolution = 0.1, double origin_x = 0.0, double origin_y = 0.0);

  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }

  // The cell containing a world point (floor). Points beyond the int32 index range are clamped;
  // callers reject non-finite points before (validWorld()).
  CellIndex cellOf(double x, double y) const {
    return {toIndex((x - origin_x_) * inverse_resolution_),
            toIndex((y - origin_y_) * inverse_resolution_)};
  }
  // World position of a cell's centre / lower-left corner.
  double centerX(std::int32_t i) const { return origin_x_ + (i + 0.5) * resolution_; }
  double centerY(std::int32_t j) const { return origin_y_ + (j + 0.5) * resolution_; }
  double cornerX(std::int32_t i) const { return origin_x_ + i * resolution_; }
  double cornerY(std::int32_t j) const { return origin_y_ + j * resolution_; }

  // Cells touched by a world rectangle (inclusive).
  CellBox boxOf(double min_x, double min_y, double max_x, double max_y) const {
    return CellBox::of(cellOf(min_x, min_y), cellOf(max_x, max_y));
  }

  friend bool operator==(const GridGeometry& a, const GridGeometry& b) {
    return a.resolution_ == b.resolution_ && a.origin_x_ == b.origin_x_ &&
           a.origin_y_ == b.origin_y_;
  }
  friend bool operator!=(const GridGeometry& a, const GridGeometry& b) { return !(a == b); }

 private:
  static std::int32_t toIndex(double scaled) {
    const double f = std::floor(scaled);
    constexpr double kLimit = 1.0e9;  // well inside int32, far beyond any map
    return static_cast<std::int32_t>(std::clamp(f, -kLimit, kLimit));
  }

  double resolution_;
  double inverse_resolution_;
  double origin_x_;
  double origin_y_;
};

}  // namespace fusion_core::environment
