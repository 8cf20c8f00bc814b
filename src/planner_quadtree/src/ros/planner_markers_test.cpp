#include "planner_markers.h"

#include <gtest/gtest.h>

#include <map>

namespace planner_quadtree {
namespace ros_adapter {
namespace {

TEST(PlannerMarkers, PathsFaceAlongTheirSegments) {
  const nav_msgs::Path p = toPathMessage({{0, 0}, {1, 0}, {1, 1}}, "map", ros::Time(5.0));
  ASSERT_EQ(p.poses.size(), 3u);
  EXPECT_EQ(p.header.frame_id, "map");
  EXPECT_NEAR(p.poses[0].pose.orientation.w, 1.0, 1e-9);                 // east
  EXPECT_NEAR(p.poses[1].pose.orientation.z, std::sin(M_PI / 4), 1e-9);  // north
  EXPECT_NEAR(p.poses[2].pose.orientation.z, std::sin(M_PI / 4), 1e-9);  // as the last segment
  EXPECT_TRUE(toPathMessage({}, "map", ros::Time(5.0)).poses.empty());
}

TEST(PlannerMarkers, CellsRoadmapAndZones) {
  OccupancyGrid grid = OccupancyGrid::filled(40, 40, 0.1, 0.0f);
  grid.fill({15, 15, 25, 25}, 100.0f);  // a 1 m box in a 4 m room
  Quadtree tree;
  ASSERT_EQ(tree.build(grid, QuadtreeConfig()), "");
  RoadmapConfig rc;
  rc.robot_size_x = rc.robot_size_y = 0.4;
  Roadmap roadmap;
  roadmap.build(tree, rc);
  SafetyZones zones;
  zones.recentre({1.0, 1.0});
  const std::vector<Vec2> path{{0.5, 0.5}, {3.5, 0.5}};
  const auto array = plannerMarkers(tree, roadmap, zones, path, 0.35, "map", ros::Time(1.0));
  std::map<std::string, const visualization_msgs::Marker*> by_ns;
  for (const auto& m : array.markers) by_ns[m.ns] = &m;
  ASSERT_EQ(by_ns.size(), 5u);
  // Four edges per leaf, a colour per point.
  const auto& cells = *by_ns.at("quadtree");
  EXPECT_EQ(cells.points.size(), 8 * tree.leafCount());
  EXPECT_EQ(cells.colors.size(), cells.points.size());
  // The box's four convex corners (the room's walls are the map edge, not cells).
  EXPECT_EQ(by_ns.at("roadmap_nodes")->points.size(), roadmap.positions().size());
  EXPECT_GE(roadmap.positions().size(), 4u);
  EXPECT_EQ(by_ns.at("roadmap_edges")->points.size() % 2, 0u);
  const auto& circle = *by_ns.at("safety_circle");
  EXPECT_NEAR(std::hypot(circle.points[0].x - 1.0, circle.points[0].y - 1.0),
              zones.config().safety_radius, 1e-9);
  const auto& corridor = *by_ns.at("corridor");
  ASSERT_EQ(corridor.points.size(), 4u);  // one segment, both sides
  EXPECT_NEAR(std::abs(corridor.points[0].y - 0.5), 0.35, 1e-9);
}

}  // namespace
}  // namespace ros_adapter
}  // namespace planner_quadtree
