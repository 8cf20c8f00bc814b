#pragma once
// Reads the parameters of the planner's nodelets once, into structs: the core's sections
// (config/planner.yaml, read by the core's strict loader) and the ROS side's `ros` section
// (config/planner_ros.yaml, documented there). A missing, unknown or wrong-typed key or an
// out-of-range value is an std::runtime_error naming the key, never a silent default.

#include <XmlRpcValue.h>
#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "planner_quadtree/core/config/planner_parameters.h"

namespace planner_quadtree {
namespace ros_adapter {

enum class MapSource { Grid, Octomap };

// The planner + navigator nodelet (planner_nodelet.cpp).
struct PlannerNodeParams {
  PlannerParameters core;
  std::string map_frame = "map";
  std::string robot_frame = "base_link";
  MapSource map_source = MapSource::Grid;
  double octomap_min_z = -0.25;        // m, voxels in [min_z, max_z] make the 2-D map
  double octomap_max_z = 0.25;         // m
  double navigator_period = 0.2;       // s between setpoints
  double transform_timeout = 0.2;      // s to wait for a goal's or the robot's transform
  double footprint_margin = -0.05;     // m added to the half size for the obstacle check
  double clear_radius = 0.6;           // m, unknown cells this close to the robot are free
  double obstacle_horizon = 2.0;       // m along the path that the navigator checks
  double blocked_replan_period = 2.0;  // s between global replans while stopped
  double blocked_timeout = 20.0;       // s stopped before an obstacle before aborting
  double marker_period = 1.0;          // s between MarkerArrays (0: none)
  double diagnostic_period = 1.0;      // s
};

// The motor-control nodelet (motor_control_nodelet.cpp).
struct MotorControlNodeParams {
  PlannerParameters core;  // uses drive, tracking and safety_monitor
  std::string map_frame = "map";
  std::string robot_frame = "base_link";
  std::string bumper_topic = "bumper";
  double command_rate = 10.0;      // Hz of cmd_vel
  double diagnostic_period = 1.0;  // s
};

// The parameter tree of a namespace as the parameter server returns it, as YAML.
YAML::Node toYaml(XmlRpc::XmlRpcValue value);

// From the tree of the private namespace `ns` (which starts every error message).
PlannerNodeParams readPlannerNodeParams(const YAML::Node& tree, const std::string& ns);
MotorControlNodeParams readMotorControlNodeParams(const YAML::Node& tree, const std::string& ns);

// Fetch ~ from the parameter server and read it.
PlannerNodeParams readPlannerNodeParams(const ros::NodeHandle& pnh);
MotorControlNodeParams readMotorControlNodeParams(const ros::NodeHandle& pnh);

}  // namespace ros_adapter
}  // namespace planner_quadtree
