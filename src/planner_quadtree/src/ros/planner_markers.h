#pragma once
// What the planner shows: paths as nav_msgs/Path, and markers for the quadtree's leaves, the
// roadmap and the navigator's safety zones (rviz, namespaces quadtree, roadmap_nodes,
// roadmap_edges, safety_circle, corridor).

#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "planner_quadtree/core/navigation/safety_zones.h"
#include "planner_quadtree/core/quadtree/quadtree.h"
#include "planner_quadtree/core/roadmap/roadmap.h"

namespace planner_quadtree {
namespace ros_adapter {

nav_msgs::Path toPathMessage(const std::vector<Vec2>& path, const std::string& frame,
                             const ros::Time& stamp);

// corridor_half: m from the path to the corridor's edge (robot half size + corridor).
visualization_msgs::MarkerArray plannerMarkers(const Quadtree& tree, const Roadmap& roadmap,
                                               const SafetyZones& zones,
                                               const std::vector<Vec2>& path, double corridor_half,
                                               const std::string& frame, const ros::Time& stamp);

}  // namespace ros_adapter
}  // namespace planner_quadtree
