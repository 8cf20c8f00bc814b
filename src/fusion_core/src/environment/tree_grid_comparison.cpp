#include "fusion_core/environment/tree_grid_comparison.h"

#include "fusion_core/environment/window_iterator.h"

#include <octomap/OcTree.h>

#include <cmath>

namespace fusion_core::environment {

TreeGridComparison compareTreeWithGrid(const octomap::OcTree& tree, const OccupancyRaster& grid,
                                       double z) {
  TreeGridComparison result;
  const CellBox raster = grid.width > 0 && grid.height > 0
                             ? CellBox::of({0, 0}, {grid.width - 1, grid.height - 1})
                             : CellBox{};
  for (WindowIterator it(raster); !it.isPastEnd(); ++it) {
    const CellIndex c = *it;  // column, row of the raster
    if (grid.at(c.x, c.y) != 100) continue;
    ++result.grid_occupied;
    const double x = grid.origin_x + (c.x + 0.5) * grid.resolution;
    const double y = grid.origin_y + (c.y + 0.5) * grid.resolution;
    const octomap::OcTreeNode* node = tree.search(x, y, z);
    if (!node) {
      ++result.grid_missing;
    } else if (!tree.isNodeOccupied(node)) {
      ++result.grid_not_occupied;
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
    for (WindowIterator cell(CellBox::of({c0, r0}, {c1, r1})); !cell.isPastEnd(); ++cell) {
      ++result.tree_occupied;
      if (!raster.contains(*cell)) {
        ++result.tree_outside;
      } else if (grid.at((*cell).x, (*cell).y) != 100) {
        ++result.tree_not_occupied;
      }
    }
  }
  return result;
}

}  // namespace fusion_core::environment
