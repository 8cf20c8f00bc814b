#include "planner_quadtree/core/config/planner_parameters.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>
#include <vector>

namespace planner_quadtree {
namespace {

struct Key {
  const char* section;
  const char* name;
  std::function<std::string(const YAML::Node&)> read;  // empty string when it took the value
};

Key number(const char* s, const char* n, double& v) {
  return {s, n, [&v](const YAML::Node& y) {
            v = y.as<double>();
            return std::string();
          }};
}

Key flag(const char* s, const char* n, bool& v) {
  return {s, n, [&v](const YAML::Node& y) {
            v = y.as<bool>();
            return std::string();
          }};
}

std::vector<Key> keys(PlannerParameters& p) {
  QuadtreeConfig& q = p.planner.global.quadtree;
  RoadmapConfig& r = p.planner.global.roadmap;
  GlobalPlannerConfig& g = p.planner.global;
  NavigatorConfig& n = p.navigator;
  DifferentialDriveConfig& d = p.motor.drive;
  TrackingGains& t = p.motor.gains;
  SafetyMonitorConfig& m = p.motor.safety;
  return {
      number("quadtree", "occupied_threshold", q.thresholds.occupied),
      number("quadtree", "free_threshold", q.thresholds.free),
      {"quadtree", "unknown_as",
       [&q](const YAML::Node& y) {
         const std::string s = y.as<std::string>();
         if (s != "mixed" && s != "full") return "must be mixed or full, not " + s;
         q.thresholds.unknown_as = s == "full" ? UnknownAs::Full : UnknownAs::Mixed;
         return std::string();
       }},
      number("quadtree", "min_cell_size", q.min_cell_size),
      number("quadtree", "refined_cell_size", q.refined_cell_size),
      number("roadmap", "robot_size_x", r.robot_size_x),
      number("roadmap", "robot_size_y", r.robot_size_y),
      flag("roadmap", "footprint_visibility", r.footprint_visibility),
      {"roadmap", "search",
       [&g](const YAML::Node& y) {
         const std::string s = y.as<std::string>();
         return parseSearchAlgorithm(s, g.search) ? std::string()
                                                  : "must be astar or dijkstra, not " + s;
       }},
      number("refinement", "path_distance", g.refinement.path_distance),
      number("refinement", "keep_radius", g.refinement.keep_radius),
      number("local_planner", "window_size", p.planner.local.window_size),
      number("local_planner", "safety_radius", p.planner.local.safety_radius),
      number("safety_zones", "safety_radius", p.zones.safety_radius),
      number("safety_zones", "corridor_half_width", p.zones.corridor_half_width),
      number("navigator", "max_speed", n.max_speed),
      number("navigator", "lookahead_min", n.lookahead_min),
      number("navigator", "lookahead_time", n.lookahead_time),
      number("navigator", "deceleration", n.deceleration),
      number("navigator", "stop_distance", n.stop_distance),
      number("navigator", "deviation_margin", n.deviation_margin),
      number("navigator", "correction_speed", n.correction_speed),
      number("navigator", "goal_tolerance", n.goal_tolerance),
      number("drive", "track", d.track),
      number("drive", "max_wheel_speed", d.max_wheel_speed),
      number("drive", "max_yaw_rate", d.max_yaw_rate),
      number("drive", "control_period", d.control_period),
      number("drive", "rotate_in_place", d.rotate_in_place),
      number("tracking", "k_tangential", t.k_tangential),
      number("tracking", "k_normal", t.k_normal),
      number("tracking", "k_heading", t.k_heading),
      number("safety_monitor", "setpoint_timeout", m.setpoint_timeout),
      number("safety_monitor", "pose_timeout", m.pose_timeout),
      number("safety_monitor", "max_position_std", m.max_position_std),
      number("safety_monitor", "max_heading_std", m.max_heading_std),
  };
}

}  // namespace

std::string validatePlannerParameters(const PlannerParameters& p) {
  for (const std::string& why :
       {validateQuadtreeConfig(p.planner.global.quadtree),
        validateRoadmapConfig(p.planner.global.roadmap),
        validateLocalPlannerConfig(p.planner.local), validateSafetyZonesConfig(p.zones),
        validateNavigatorConfig(p.navigator), validateDifferentialDriveConfig(p.motor.drive),
        validateTrackingGains(p.motor.gains), validateSafetyMonitorConfig(p.motor.safety)}) {
    if (!why.empty()) return why;
  }
  return {};
}

std::string loadPlannerParameters(const std::string& path, PlannerParameters& out) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return path + ": " + e.what();
  }
  return readPlannerParameters(root, path, out);
}

std::string readPlannerParameters(const YAML::Node& root, const std::string& where,
                                  PlannerParameters& out) {
  const std::string& path = where;
  PlannerParameters p;
  const std::vector<Key> table = keys(p);
  std::map<std::string, std::set<std::string>> known;
  for (const Key& k : table) known[k.section].insert(k.name);
  if (!root.IsMap()) return path + ": not a map of sections";
  for (const auto& section : root) {
    const std::string s = section.first.as<std::string>();
    if (!known.count(s)) return path + ": unknown section " + s;
    if (!section.second.IsMap()) return path + ": section " + s + " is not a map";
    for (const auto& key : section.second) {
      if (!known[s].count(key.first.as<std::string>())) {
        return path + ": unknown key " + s + "." + key.first.as<std::string>();
      }
    }
  }
  for (const Key& k : table) {
    const YAML::Node node = root[k.section][k.name];
    if (!node) return path + ": missing " + std::string(k.section) + "." + k.name;
    std::string why;
    try {
      why = k.read(node);
    } catch (const YAML::Exception&) {
      why = "has the wrong type";
    }
    if (!why.empty()) return path + ": " + k.section + "." + k.name + " " + why;
  }
  const std::string why = validatePlannerParameters(p);
  if (!why.empty()) {
    // Name the key: the file's values taken one by one over the defaults, the first one
    // after which the parameters are invalid.
    PlannerParameters d;
    const std::vector<Key> defaults = keys(d);
    for (const Key& k : defaults) {
      const YAML::Node node = root[k.section][k.name];
      k.read(node);
      const std::string bad = validatePlannerParameters(d);
      if (!bad.empty()) {
        return path + ": " + k.section + "." + k.name + " = " + node.Scalar() + ": " + bad;
      }
    }
    return path + ": " + why;
  }
  out = p;
  return {};
}

}  // namespace planner_quadtree
