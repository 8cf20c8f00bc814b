// Does an OctoMap layer agree with an occupancy raster (e.g. a map_saver PGM)? Every occupied cell
// (value 100) of the raster must be an occupied voxel of the tree at height z, and every occupied
// voxel of that layer must fall on occupied cells (a pruned voxel covers several). Used by
// tools/bt_check.cpp (fusion_core_bt_check) for the environment rostest.
#pragma once

#include "fusion_core/environment/occupancy_raster.h"

#include <cstddef>

namespace octomap {
class OcTree;
}

namespace fusion_core::environment {

struct TreeGridComparison {
  std::size_t grid_occupied = 0;      // occupied raster cells
  std::size_t grid_missing = 0;       // ... with no voxel in the tree
  std::size_t grid_not_occupied = 0;  // ... whose voxel is free
  std::size_t tree_occupied = 0;      // raster cells covered by occupied voxels of the layer
  std::size_t tree_outside = 0;       // ... outside the raster
  std::size_t tree_not_occupied = 0;  // ... on raster cells that are not occupied

  bool match() const {
    return grid_missing == 0 && grid_not_occupied == 0 && tree_outside == 0 &&
           tree_not_occupied == 0;
  }
};

TreeGridComparison compareTreeWithGrid(const octomap::OcTree& tree, const OccupancyRaster& grid,
                                       double z);

}  // namespace fusion_core::environment
