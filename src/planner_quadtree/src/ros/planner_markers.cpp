#include "planner_markers.h"

#include <cmath>

namespace planner_quadtree {
namespace ros_adapter {
namespace {

geometry_msgs::Point point(const Vec2& p, double z = 0.02) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = z;
  return q;
}

std_msgs::ColorRGBA colour(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

visualization_msgs::Marker marker(const std::string& ns, int type, const std::string& frame,
                                  const ros::Time& stamp, double width) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = width;
  m.color = colour(1.0f, 1.0f, 1.0f);
  return m;
}

}  // namespace

nav_msgs::Path toPathMessage(const std::vector<Vec2>& path, const std::string& frame,
                             const ros::Time& stamp) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  for (std::size_t i = 0; i < path.size(); ++i) {
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    p.pose.position = point(path[i], 0.0);
    // Each pose faces along its segment (the last one along the one before it).
    const Vec2 d = i + 1 < path.size() ? path[i + 1] - path[i]
                                       : (i > 0 ? path[i] - path[i - 1] : Vec2(1.0, 0.0));
    const double yaw = std::atan2(d.y(), d.x());
    p.pose.orientation.z = std::sin(yaw / 2.0);
    p.pose.orientation.w = std::cos(yaw / 2.0);
    msg.poses.push_back(p);
  }
  return msg;
}

visualization_msgs::MarkerArray plannerMarkers(const Quadtree& tree, const Roadmap& roadmap,
                                               const SafetyZones& zones,
                                               const std::vector<Vec2>& path, double corridor_half,
                                               const std::string& frame, const ros::Time& stamp) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray array;
  // Leaf outlines: Empty green, Mixed orange, Full red.
  Marker cells = marker("quadtree", Marker::LINE_LIST, frame, stamp, 0.01);
  for (const QuadtreeNode& n : tree.leaves()) {
    const Vec2 a = tree.cornerOf(n.x, n.y), b = tree.cornerOf(n.x + n.size(), n.y + n.size());
    const std_msgs::ColorRGBA c = n.label == CellLabel::Empty  ? colour(0.2f, 0.8f, 0.2f, 0.4f)
                                  : n.label == CellLabel::Full ? colour(0.9f, 0.1f, 0.1f)
                                                               : colour(1.0f, 0.6f, 0.0f);
    const Vec2 corners[4] = {a, {b.x(), a.y()}, b, {a.x(), b.y()}};
    for (int k = 0; k < 4; ++k) {
      cells.points.push_back(point(corners[k]));
      cells.points.push_back(point(corners[(k + 1) % 4]));
      cells.colors.push_back(c);
      cells.colors.push_back(c);
    }
  }
  array.markers.push_back(cells);
  if (roadmap.built()) {
    Marker nodes = marker("roadmap_nodes", Marker::SPHERE_LIST, frame, stamp, 0.06);
    nodes.color = colour(0.1f, 0.3f, 1.0f);
    Marker edges = marker("roadmap_edges", Marker::LINE_LIST, frame, stamp, 0.01);
    edges.color = colour(0.4f, 0.6f, 1.0f, 0.5f);
    const auto& positions = roadmap.positions();
    for (std::size_t i = 0; i < positions.size(); ++i) {
      nodes.points.push_back(point(positions[i], 0.04));
      for (const WeightedEdge& e : roadmap.graph().edges(i)) {
        if (e.to <= i) continue;  // undirected: each edge once
        edges.points.push_back(point(positions[i], 0.03));
        edges.points.push_back(point(positions[e.to], 0.03));
      }
    }
    array.markers.push_back(nodes);
    array.markers.push_back(edges);
  }
  Marker circle = marker("safety_circle", Marker::LINE_STRIP, frame, stamp, 0.02);
  circle.color = colour(1.0f, 1.0f, 0.0f);
  const double r = zones.config().safety_radius;
  for (int k = 0; k <= 48; ++k) {
    const double a = 2.0 * M_PI * k / 48.0;
    circle.points.push_back(point(zones.centre() + r * Vec2(std::cos(a), std::sin(a)), 0.05));
  }
  array.markers.push_back(circle);
  // The manoeuvre corridor: each path segment offset to both sides.
  Marker corridor = marker("corridor", Marker::LINE_LIST, frame, stamp, 0.015);
  corridor.color = colour(0.0f, 1.0f, 1.0f, 0.7f);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    if (d.norm() < 1e-9) continue;
    const Vec2 n = Vec2(-d.y(), d.x()).normalized() * corridor_half;
    for (double side : {1.0, -1.0}) {
      corridor.points.push_back(point(path[i] + side * n, 0.05));
      corridor.points.push_back(point(path[i + 1] + side * n, 0.05));
    }
  }
  array.markers.push_back(corridor);
  return array;
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
