#include "fusion_core/environment/tree_grid_comparison.h"

#include "fusion_core/environment/map_server_io.h"
#include "fusion_core/environment/octomap_output.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <random>

namespace fusion_core::environment {
namespace {

// The rostest's chain without ROS: global map -> .bt and map_server PGM -> compare.
TEST(TreeGridComparison, BtAndPgmOfTheSameMapMatchAndADifferenceIsFound) {
  GlobalMap map(GridGeometry(0.1), GlobalMapParams{});
  map.addSensor("sonar");
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> lr(-3.0f, 3.0f);
  for (int y = -15; y < 20; ++y)
    for (int x = -25; x < 10; ++x)
      if (rng() % 3) map.setMessage("sonar", {x, y}, lr(rng));
  // Exact-threshold cells: belief 0.64 +- a little, where rounding could disagree.
  map.setMessage("sonar", {30, 30}, std::log(0.6401f / 0.3599f));
  map.setMessage("sonar", {31, 30}, std::log(0.6399f / 0.3601f));

  char dir[] = "/tmp/fusion_bt_check_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string base = dir;
  auto tree = buildOcTree(map, OctomapParams{});
  ASSERT_TRUE(writeBinaryTree(*tree, base + "/map.bt"));
  writeMapServerMap(map.exportOccupancy(), base + "/map.yaml");

  octomap::OcTree loaded(0.1);
  ASSERT_TRUE(loaded.readBinary(base + "/map.bt"));
  OccupancyRaster grid = readMapServerMap(base + "/map.yaml");
  TreeGridComparison c = compareTreeWithGrid(loaded, grid, 0.0);
  EXPECT_TRUE(c.match()) << c.grid_missing << " " << c.grid_not_occupied << " " << c.tree_outside
                         << " " << c.tree_not_occupied;
  EXPECT_GT(c.grid_occupied, 100u);
  EXPECT_EQ(c.grid_occupied, c.tree_occupied);

  // One occupied cell turned free in the grid, one free cell turned occupied: both are found.
  int flipped_free = 0, flipped_occupied = 0;
  for (auto& v : grid.data) {
    if (v == 100 && !flipped_free) {
      v = 0;
      ++flipped_free;
    } else if (v == 0 && !flipped_occupied) {
      v = 100;
      ++flipped_occupied;
    }
  }
  c = compareTreeWithGrid(loaded, grid, 0.0);
  EXPECT_FALSE(c.match());
  EXPECT_EQ(c.tree_not_occupied, 1u);
  EXPECT_EQ(c.grid_not_occupied, 1u);
  // Another layer height finds no voxels at all.
  EXPECT_GT(compareTreeWithGrid(loaded, readMapServerMap(base + "/map.yaml"), 1.0).grid_missing,
            100u);
  std::system(("rm -rf " + base).c_str());
}

}  // namespace
}  // namespace fusion_core::environment
