#include "map_conversion.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <octomap_msgs/conversions.h>

namespace planner_quadtree {
namespace ros_adapter {
namespace {

nav_msgs::OccupancyGrid gridMessage(int w, int h) {
  nav_msgs::OccupancyGrid m;
  m.info.width = w;
  m.info.height = h;
  m.info.resolution = 0.1;
  m.info.origin.position.x = -1.0;
  m.info.origin.position.y = 2.0;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(static_cast<std::size_t>(w) * h, 0);
  return m;
}

TEST(MapConversion, GridMessage) {
  nav_msgs::OccupancyGrid m = gridMessage(4, 3);
  m.data[1 * 4 + 2] = 100;
  m.data[0] = -1;
  OccupancyGrid g;
  ASSERT_EQ(fromMessage(m, &g), "");
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_DOUBLE_EQ(g.origin_x, -1.0);
  EXPECT_FLOAT_EQ(g.at(2, 1), 100.0f);  // row-major, row 0 at the origin
  EXPECT_FLOAT_EQ(g.at(0, 0), -1.0f);

  m.data.pop_back();
  EXPECT_NE(fromMessage(m, &g).find("11 values for 4 x 3"), std::string::npos);
  m = gridMessage(4, 3);
  m.info.origin.orientation.z = 0.38;
  m.info.origin.orientation.w = 0.92;
  EXPECT_NE(fromMessage(m, &g).find("rotated"), std::string::npos);
  m = gridMessage(4, 3);
  m.data[3] = 101;
  EXPECT_NE(fromMessage(m, &g), "");
}

TEST(MapConversion, UpdatesPatchTheGridOrAreRefused) {
  OccupancyGrid g;
  ASSERT_EQ(fromMessage(gridMessage(5, 4), &g), "");
  map_msgs::OccupancyGridUpdate u;
  u.x = 1;
  u.y = 2;
  u.width = 3;
  u.height = 2;
  u.data = {100, 100, 100, 0, -1, 0};
  CellRect changed;
  ASSERT_EQ(applyUpdate(u, &g, &changed), "");
  EXPECT_EQ(changed.x0, 1);
  EXPECT_EQ(changed.y0, 2);
  EXPECT_EQ(changed.x1, 4);
  EXPECT_EQ(changed.y1, 4);
  EXPECT_FLOAT_EQ(g.at(3, 2), 100.0f);
  EXPECT_FLOAT_EQ(g.at(2, 3), -1.0f);

  const OccupancyGrid before = g;
  u.x = 3;  // 3 + 3 > 5
  EXPECT_NE(applyUpdate(u, &g, &changed).find("outside"), std::string::npos);
  u.x = 0;
  u.data.pop_back();
  EXPECT_NE(applyUpdate(u, &g, &changed).find("5 values"), std::string::npos);
  u.data = {0, 0, 0, 0, 0, 120};
  EXPECT_NE(applyUpdate(u, &g, &changed).find("120"), std::string::npos);
  EXPECT_EQ(g.values, before.values);  // a refused update changes nothing
}

TEST(MapConversion, ChangedCellsIsTheBoundingBox) {
  OccupancyGrid a;
  ASSERT_EQ(fromMessage(gridMessage(6, 6), &a), "");
  OccupancyGrid b = a;
  EXPECT_TRUE(changedCells(a, b).empty());
  b.at(1, 4) = 100;
  b.at(3, 2) = -1;
  const CellRect r = changedCells(a, b);
  EXPECT_EQ(r.x0, 1);
  EXPECT_EQ(r.y0, 2);
  EXPECT_EQ(r.x1, 4);
  EXPECT_EQ(r.y1, 5);
  EXPECT_TRUE(sameGeometry(a, b));
  b.origin_x += 0.1;
  EXPECT_FALSE(sameGeometry(a, b));
}

TEST(MapConversion, OctomapLayerBecomesBeliefs) {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(0.25f, 0.15f, 0.05f), true);   // occupied
  tree.updateNode(octomap::point3d(0.55f, 0.35f, 0.05f), false);  // free
  tree.updateNode(octomap::point3d(0.45f, 0.15f, 1.05f), true);   // above the slice
  octomap_msgs::Octomap msg;
  ASSERT_TRUE(octomap_msgs::fullMapToMsg(tree, msg));
  OccupancyGrid g;
  ASSERT_EQ(fromOctomap(msg, -0.25, 0.25, &g), "");
  EXPECT_EQ(g.encoding, ValueEncoding::Probability);
  EXPECT_NEAR(g.resolution, 0.1, 1e-9);
  auto cell = [&g](double x, double y) {
    return g.at(static_cast<int>((x - g.origin_x) / g.resolution),
                static_cast<int>((y - g.origin_y) / g.resolution));
  };
  EXPECT_GT(cell(0.25, 0.15), 0.64f);
  EXPECT_LT(cell(0.55, 0.35), 0.5f);
  EXPECT_TRUE(std::isnan(cell(0.45, 0.15)));  // only the voxel at z = 1 covers it
  ASSERT_TRUE(octomap_msgs::binaryMapToMsg(tree, msg));
  ASSERT_EQ(fromOctomap(msg, -0.25, 0.25, &g), "");
  EXPECT_GT(cell(0.25, 0.15), 0.64f);
}

}  // namespace
}  // namespace ros_adapter
}  // namespace planner_quadtree
