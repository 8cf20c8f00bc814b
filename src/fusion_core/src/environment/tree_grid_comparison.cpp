#include "fusion_core/environment/tree_grid_comparison.h"

#include <octomap/OcTree.h>

#include <cmath>

namespace fusion_core::environment {

TreeGridComparison compareTreeWithGrid(const octomap::OcTree& tree, const OccupancyRaster& grid,
                                       double z) {
  TreeGridComparison result;
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      if (grid.at(column, row) != 100) continue;
      ++result.grid_occupied;
      const double x = grid.origin_x + (column + 0.5) * grid.resolution;
      const double y = grid.origin_y + (row + 0.5) * grid.resolution;
      const octomap::OcTreeNode* node = tree.search(x, y, z);
      if (!node) {
        ++result.grid_missing;
      } else if (!tree.isNodeOccupied(node)) {
        ++result.grid_not_occupied;
      }
    }
  }
  const double inv = 1.0 / grid.resolution;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const double half = 0.5 * it.getSize();
    if (std::fabs(it.getZ() - z) > half || !tree.isNodeOccupied(*it)) continue;
    // Raster cells whose centres lie in the voxel's footprint.
    const int c0 = static_cast<int>(std::ceil((it.getX() - half - grid.origin_x) * inv - 0.5));
    const int c1 = static_cast<int>(std::floor((it.getX() + half - grid.origin_x) * inv - 0.5));
    const int r0 = static_cast<int>(std::ceil((it.getY() - half - grid.origin_y) * inv - 0.5));
    const int r1 = static_cast<int>(std::floor((it.getY() + half - grid.origin_y) * inv - 0.5));
    for (int row = r0; row <= r1; ++row) {
      for (int column = c0; column <= c1; ++column) {
        ++result.tree_occupied;
        if (column < 0 || row < 0 || column >= grid.width || row >= grid.height) {
          ++result.tree_outside;
        } else if (grid.at(column, row) != 100) {
          ++result.tree_not_occupied;
        }
      }
    }
  }
  return result;
}

}  // namespace fusion_core::environment
