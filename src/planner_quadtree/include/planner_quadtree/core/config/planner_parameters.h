#pragma once
// Every parameter of the planner core in one struct, read from config/planner.yaml (the
// documented defaults). The struct's own defaults equal the file's (a test checks it).

#include "planner_quadtree/core/navigation/motor_control.h"
#include "planner_quadtree/core/navigation/navigator.h"
#include "planner_quadtree/core/planners/path_planner.h"

#include <string>

namespace YAML {
class Node;
}

namespace planner_quadtree {

struct PlannerParameters {
  PathPlannerConfig planner;
  SafetyZonesConfig zones;
  NavigatorConfig navigator;
  MotorControlConfig motor;
};

// Empty string, or what is wrong (unreadable file, missing or unknown key, bad value).
std::string loadPlannerParameters(const std::string& path, PlannerParameters& out);
// The same from a parsed tree (e.g. the ROS parameter server's); `where` starts each error.
std::string readPlannerParameters(const YAML::Node& root, const std::string& where,
                                  PlannerParameters& out);
std::string validatePlannerParameters(const PlannerParameters& p);

}  // namespace planner_quadtree
