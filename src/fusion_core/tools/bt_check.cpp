// fusion_core_bt_check: does an OctoMap .bt agree with a map_server PGM + YAML map?
//
//   fusion_core_bt_check MAP.bt MAP.yaml [--z Z]
//
// Every occupied pixel of the PGM map must be an occupied voxel of the tree (at height Z, the
// layer the environment map writes, default 0), and every occupied voxel of that layer must fall
// on occupied pixels (tree_grid_comparison.h). Prints the counts; exit code 0 on a match, 1 on a
// mismatch, 2 on bad usage or unreadable files. For a map saved by map_saver, run it with
// --occ 64 --free 36 so that its thresholds are the map's (0.64, 0.36).
#include "fusion_core/environment/map_server_io.h"
#include "fusion_core/environment/tree_grid_comparison.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace fusion_core::environment;

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--z")) {
    std::cerr << "usage: " << argv[0] << " MAP.bt MAP.yaml [--z Z]\n";
    return 2;
  }
  double z = 0.0;
  if (argc == 5) {
    char* end = nullptr;
    z = std::strtod(argv[4], &end);
    if (!end || *end != '\0' || !std::isfinite(z)) {
      std::cerr << "bt_check: bad --z value " << argv[4] << "\n";
      return 2;
    }
  }
  OccupancyRaster grid;
  try {
    grid = readMapServerMap(argv[2]);
  } catch (const MapIoError& e) {
    std::cerr << "bt_check: " << e.what() << "\n";
    return 2;
  }
  octomap::OcTree tree(0.1);
  if (!tree.readBinary(std::string(argv[1]))) {
    std::cerr << "bt_check: cannot read OctoMap binary tree " << argv[1] << "\n";
    return 2;
  }
  const TreeGridComparison c = compareTreeWithGrid(tree, grid, z);
  std::cout << "grid: " << grid.width << " x " << grid.height << " cells at " << grid.resolution
            << " m, " << c.grid_occupied << " occupied; " << c.grid_missing
            << " missing in the tree, " << c.grid_not_occupied << " not occupied in the tree\n"
            << "tree: " << tree.getNumLeafNodes() << " leaves at " << tree.getResolution() << " m, "
            << c.tree_occupied << " occupied cells in layer z = " << z << "; " << c.tree_outside
            << " outside the grid, " << c.tree_not_occupied << " not occupied in the grid\n"
            << (c.match() ? "MATCH" : "MISMATCH") << "\n";
  return c.match() ? 0 : 1;
}
