#pragma once
// The planner's input: an occupancy belief grid (nav_msgs/OccupancyGrid's content, or the
// environment fusion's probabilities), and the thresholds that turn a belief into a class.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace planner_quadtree {

using Vec2 = Eigen::Vector2d;

enum class ValueEncoding : std::uint8_t {
  Percent,      // 0..100, -1 unknown (nav_msgs/OccupancyGrid)
  Probability,  // 0..1, NaN or negative unknown (the fusion's belief)
};

enum class CellClass : std::uint8_t { Free, Occupied, Unknown };

// Cells (x, y) with x0 <= x < x1 and y0 <= y < y1.
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool intersects(const CellRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  CellRect intersection(const CellRect& o) const;
  long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
};

struct OccupancyGrid {
  double resolution = 0.1;  // m per cell
  double origin_x = 0.0;    // m, map frame, lower-left corner of cell (0, 0)
  double origin_y = 0.0;
  int width = 0;  // cells along x
  int height = 0;
  ValueEncoding encoding = ValueEncoding::Percent;
  std::vector<float> values;  // row-major, row 0 at origin_y (ROS convention)

  static OccupancyGrid filled(int width, int height, double resolution, float value,
                              ValueEncoding encoding = ValueEncoding::Percent);
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  float& at(int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; }
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
  CellRect bounds() const { return {0, 0, width, height}; }
  // Sets every cell of the rectangle (clipped to the grid) to value.
  void fill(const CellRect& rect, float value);
  // Map-frame point of a cell coordinate (not rounded): origin + c * resolution.
  Vec2 toWorld(double cx, double cy) const {
    return {origin_x + cx * resolution, origin_y + cy * resolution};
  }
  bool containsPoint(const Vec2& p) const;
};

// A value the encoding allows: a belief in range, or the encoding's unknown.
bool isValidValue(float value, ValueEncoding encoding);

// Empty string when the grid is usable; otherwise why not (size, resolution, values).
std::string validateGrid(const OccupancyGrid& grid);

enum class UnknownAs : std::uint8_t { Mixed, Full };

struct OccupancyThresholds {
  double occupied = 0.64;  // belief above it: Occupied (thesis 6.3.3.1)
  double free = 0.64;      // belief at or below it: Free; between the two: Unknown
  UnknownAs unknown_as = UnknownAs::Mixed;
};

std::string validateThresholds(const OccupancyThresholds& t);

CellClass classify(float value, ValueEncoding encoding, const OccupancyThresholds& t);

}  // namespace planner_quadtree
