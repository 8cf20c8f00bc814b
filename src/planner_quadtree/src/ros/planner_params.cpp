#include "planner_params.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace planner_quadtree {
namespace ros_adapter {
namespace {

// The `ros` section: every key required and known, typed and range-checked.
class RosSection {
 public:
  RosSection(const YAML::Node& tree, const std::string& ns) : ns_(ns) {
    if (!tree.IsMap() || !tree["ros"]) fail("ros", "is missing (config/planner_ros.yaml)");
    node_ = tree["ros"];
    if (!node_.IsMap()) fail("ros", "must be a map of parameters");
  }
  double number(const std::string& key, double min, double max) {
    const YAML::Node v = get(key);
    double d = 0.0;
    // A YAML boolean would read as 1/0 through some paths: refuse anything but a number.
    if (!v.IsScalar() || v.Tag() == "!" || !YAML::convert<double>::decode(v, d) || isBool(v)) {
      fail("ros/" + key, "must be a number");
    }
    if (!(d >= min && d <= max)) {
      fail("ros/" + key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                             "], not " + v.Scalar());
    }
    return d;
  }
  std::string text(const std::string& key) {
    const YAML::Node v = get(key);
    if (!v.IsScalar() || v.Scalar().empty() || isBool(v) || isNumber(v)) {
      fail("ros/" + key, "must be a non-empty string");
    }
    return v.Scalar();
  }
  // Every key of the section must have been read: a misspelt one would be ignored.
  void checkUnknown() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail("ros/" + k, "is not a parameter of this node");
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(ns_ + "/" + key + " " + what);
  }

 private:
  YAML::Node get(const std::string& key) {
    used_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) fail("ros/" + key, "is missing");
    return v;
  }
  static bool isBool(const YAML::Node& v) {
    bool b = false;
    return YAML::convert<bool>::decode(v, b);
  }
  static bool isNumber(const YAML::Node& v) {
    double d = 0.0;
    return YAML::convert<double>::decode(v, d);
  }

  std::string ns_;
  YAML::Node node_;
  std::set<std::string> used_;
};

// The core's sections: everything but `ros`, through the core's strict loader.
PlannerParameters readCore(const YAML::Node& tree, const std::string& ns) {
  YAML::Node core(YAML::NodeType::Map);
  if (tree.IsMap()) {
    for (const auto& kv : tree) {
      if (kv.first.as<std::string>() != "ros") core[kv.first] = kv.second;
    }
  }
  PlannerParameters p;
  const std::string why = readPlannerParameters(core, ns, p);
  if (!why.empty()) throw std::runtime_error(why);
  return p;
}

// Both nodes: the map frame and the frame whose tf from it is the robot's pose.
void readFrames(RosSection& r, std::string* map_frame, std::string* robot_frame) {
  *map_frame = r.text("map_frame");
  *robot_frame = r.text("robot_frame");
}

constexpr double kHuge = std::numeric_limits<double>::max();

YAML::Node fetch(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue value;
  if (!pnh.getParam(pnh.getNamespace(), value)) {
    throw std::runtime_error(pnh.getNamespace() + " has no parameters (load config/planner.yaml)");
  }
  return toYaml(value);
}

}  // namespace

YAML::Node toYaml(XmlRpc::XmlRpcValue value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(value));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(value));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(static_cast<double>(value));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(value));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node list(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i) list.push_back(toYaml(value[i]));
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto& kv : value) map[kv.first] = toYaml(kv.second);
      return map;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

PlannerNodeParams readPlannerNodeParams(const YAML::Node& tree, const std::string& ns) {
  PlannerNodeParams p;
  p.core = readCore(tree, ns);
  RosSection r(tree, ns);
  readFrames(r, &p.map_frame, &p.robot_frame);
  const std::string source = r.text("map_source");
  if (source == "grid") {
    p.map_source = MapSource::Grid;
  } else if (source == "octomap") {
    p.map_source = MapSource::Octomap;
  } else {
    r.fail("ros/map_source", "must be grid or octomap, not " + source);
  }
  p.octomap_min_z = r.number("octomap_min_z", -kHuge, kHuge);
  p.octomap_max_z = r.number("octomap_max_z", p.octomap_min_z, kHuge);
  p.navigator_period = r.number("navigator_period", 0.01, 10.0);
  p.transform_timeout = r.number("transform_timeout", 0.0, 10.0);
  p.footprint_margin = r.number("footprint_margin",
                                -0.5 * std::min(p.core.planner.global.roadmap.robot_size_x,
                                                p.core.planner.global.roadmap.robot_size_y),
                                1.0);
  p.clear_radius = r.number("clear_radius", 0.0, 10.0);
  p.obstacle_horizon = r.number("obstacle_horizon", 0.0, 100.0);
  p.blocked_replan_period = r.number("blocked_replan_period", 0.01, 3600.0);
  p.blocked_timeout = r.number("blocked_timeout", 0.0, 3600.0);
  p.marker_period = r.number("marker_period", 0.0, 3600.0);
  p.diagnostic_period = r.number("diagnostic_period", 0.01, 3600.0);
  r.checkUnknown();
  return p;
}

MotorControlNodeParams readMotorControlNodeParams(const YAML::Node& tree, const std::string& ns) {
  MotorControlNodeParams p;
  p.core = readCore(tree, ns);
  RosSection r(tree, ns);
  readFrames(r, &p.map_frame, &p.robot_frame);
  p.bumper_topic = r.text("bumper_topic");
  p.command_rate = r.number("command_rate", 0.1, 1000.0);
  p.diagnostic_period = r.number("diagnostic_period", 0.01, 3600.0);
  r.checkUnknown();
  return p;
}

PlannerNodeParams readPlannerNodeParams(const ros::NodeHandle& pnh) {
  return readPlannerNodeParams(fetch(pnh), pnh.getNamespace());
}

MotorControlNodeParams readMotorControlNodeParams(const ros::NodeHandle& pnh) {
  return readMotorControlNodeParams(fetch(pnh), pnh.getNamespace());
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
