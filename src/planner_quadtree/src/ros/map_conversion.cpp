#include "map_conversion.h"

#include <octomap/OcTree.h>
#include <octomap_msgs/conversions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace planner_quadtree {
namespace ros_adapter {

std::string fromMessage(const nav_msgs::OccupancyGrid& msg, OccupancyGrid* grid) {
  const auto& q = msg.info.origin.orientation;
  // The core's grid is axis-aligned in the map frame.
  if (std::abs(q.x) > 1e-6 || std::abs(q.y) > 1e-6 || std::abs(q.z) > 1e-6) {
    return "the map's origin is rotated (only axis-aligned maps are supported)";
  }
  const std::size_t cells = static_cast<std::size_t>(msg.info.width) * msg.info.height;
  if (msg.data.size() != cells) {
    return "the map has " + std::to_string(msg.data.size()) + " values for " +
           std::to_string(msg.info.width) + " x " + std::to_string(msg.info.height) + " cells";
  }
  OccupancyGrid g;
  g.resolution = msg.info.resolution;
  g.origin_x = msg.info.origin.position.x;
  g.origin_y = msg.info.origin.position.y;
  g.width = static_cast<int>(msg.info.width);
  g.height = static_cast<int>(msg.info.height);
  g.encoding = ValueEncoding::Percent;
  g.values.assign(msg.data.begin(), msg.data.end());
  const std::string why = validateGrid(g);
  if (!why.empty()) return why;
  *grid = std::move(g);
  return {};
}

std::string applyUpdate(const map_msgs::OccupancyGridUpdate& msg, OccupancyGrid* grid,
                        CellRect* changed) {
  const long x1 = static_cast<long>(msg.x) + msg.width, y1 = static_cast<long>(msg.y) + msg.height;
  if (msg.x < 0 || msg.y < 0 || x1 > grid->width || y1 > grid->height) {
    return "the update [" + std::to_string(msg.x) + ", " + std::to_string(x1) + ") x [" +
           std::to_string(msg.y) + ", " + std::to_string(y1) + ") is outside the " +
           std::to_string(grid->width) + " x " + std::to_string(grid->height) + " map";
  }
  if (msg.data.size() != static_cast<std::size_t>(msg.width) * msg.height) {
    return "the update has " + std::to_string(msg.data.size()) + " values for " +
           std::to_string(msg.width) + " x " + std::to_string(msg.height) + " cells";
  }
  for (const auto v : msg.data) {
    if (!isValidValue(v, ValueEncoding::Percent)) {
      return "the update has the value " + std::to_string(v) + " (0..100 or -1)";
    }
  }
  for (std::uint32_t r = 0; r < msg.height; ++r) {
    for (std::uint32_t c = 0; c < msg.width; ++c) {
      grid->at(msg.x + static_cast<int>(c), msg.y + static_cast<int>(r)) =
          msg.data[r * msg.width + c];
    }
  }
  *changed = {msg.x, msg.y, static_cast<int>(x1), static_cast<int>(y1)};
  return {};
}

std::string fromOctomap(const octomap_msgs::Octomap& msg, double min_z, double max_z,
                        OccupancyGrid* grid) {
  std::unique_ptr<octomap::AbstractOcTree> abstract(msg.binary ? octomap_msgs::binaryMsgToMap(msg)
                                                               : octomap_msgs::fullMsgToMap(msg));
  auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
  if (!tree) return "the OctoMap message is not an OcTree (id " + msg.id + ")";
  const double res = tree->getResolution();
  if (tree->size() == 0) return "the OctoMap is empty";
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  // Cells aligned with the tree's voxels: their edges are multiples of the resolution.
  const double ox = std::floor(x0 / res + 1e-6) * res, oy = std::floor(y0 / res + 1e-6) * res;
  OccupancyGrid g;
  g.resolution = res;
  g.origin_x = ox;
  g.origin_y = oy;
  g.width = std::max(1, static_cast<int>(std::ceil((x1 - ox) / res - 1e-6)));
  g.height = std::max(1, static_cast<int>(std::ceil((y1 - oy) / res - 1e-6)));
  g.encoding = ValueEncoding::Probability;
  g.values.assign(static_cast<std::size_t>(g.width) * g.height,
                  std::numeric_limits<float>::quiet_NaN());
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    const double z = it.getZ();
    if (z < min_z || z > max_z) continue;
    const float p = static_cast<float>(it->getOccupancy());
    // A leaf may be a merged block of several cells.
    const double half = it.getSize() / 2.0;
    const int cx0 = static_cast<int>(std::floor((it.getX() - half - ox) / res + 1e-6));
    const int cy0 = static_cast<int>(std::floor((it.getY() - half - oy) / res + 1e-6));
    const int n = std::max(1, static_cast<int>(std::lround(it.getSize() / res)));
    for (int y = std::max(0, cy0); y < std::min(g.height, cy0 + n); ++y) {
      for (int x = std::max(0, cx0); x < std::min(g.width, cx0 + n); ++x) {
        float& v = g.at(x, y);
        v = std::isnan(v) ? p : std::max(v, p);  // several z layers: the most occupied
      }
    }
  }
  const std::string why = validateGrid(g);
  if (!why.empty()) return why;
  *grid = std::move(g);
  return {};
}

bool sameGeometry(const OccupancyGrid& a, const OccupancyGrid& b) {
  return a.width == b.width && a.height == b.height && a.encoding == b.encoding &&
         std::abs(a.resolution - b.resolution) < 1e-9 && std::abs(a.origin_x - b.origin_x) < 1e-9 &&
         std::abs(a.origin_y - b.origin_y) < 1e-9;
}

CellRect changedCells(const OccupancyGrid& before, const OccupancyGrid& after) {
  CellRect r{after.width, after.height, 0, 0};
  for (int y = 0; y < after.height; ++y) {
    for (int x = 0; x < after.width; ++x) {
      const float a = before.at(x, y), b = after.at(x, y);
      if (a == b || (std::isnan(a) && std::isnan(b))) continue;
      r.x0 = std::min(r.x0, x);
      r.y0 = std::min(r.y0, y);
      r.x1 = std::max(r.x1, x + 1);
      r.y1 = std::max(r.y1, y + 1);
    }
  }
  return r.empty() ? CellRect{} : r;
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
