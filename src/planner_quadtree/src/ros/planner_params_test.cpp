#include "planner_params.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace planner_quadtree {
namespace ros_adapter {
namespace {

// The tree launch/planner.launch gives a node: config/planner.yaml plus its section of
// config/planner_ros.yaml.
YAML::Node shippedTree(const std::string& node) {
  YAML::Node tree = YAML::LoadFile(std::string(PLANNER_CONFIG_DIR) + "/planner.yaml");
  tree["ros"] = YAML::LoadFile(std::string(PLANNER_CONFIG_DIR) + "/planner_ros.yaml")[node]["ros"];
  return tree;
}

// The error message of reading `tree` as the planner's parameters ("" if none).
std::string plannerError(const YAML::Node& tree) {
  try {
    readPlannerNodeParams(tree, "/planner");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

TEST(PlannerParams, ShippedFilesReadAsTheDocumentedDefaults) {
  const PlannerNodeParams p = readPlannerNodeParams(shippedTree("planner"), "/planner");
  const PlannerNodeParams defaults;
  EXPECT_EQ(p.map_frame, defaults.map_frame);
  EXPECT_EQ(p.robot_frame, defaults.robot_frame);
  EXPECT_EQ(p.map_source, MapSource::Grid);
  EXPECT_DOUBLE_EQ(p.octomap_min_z, defaults.octomap_min_z);
  EXPECT_DOUBLE_EQ(p.octomap_max_z, defaults.octomap_max_z);
  EXPECT_DOUBLE_EQ(p.navigator_period, defaults.navigator_period);
  EXPECT_DOUBLE_EQ(p.transform_timeout, defaults.transform_timeout);
  EXPECT_DOUBLE_EQ(p.footprint_margin, defaults.footprint_margin);
  EXPECT_DOUBLE_EQ(p.clear_radius, defaults.clear_radius);
  EXPECT_DOUBLE_EQ(p.obstacle_horizon, defaults.obstacle_horizon);
  EXPECT_DOUBLE_EQ(p.blocked_replan_period, defaults.blocked_replan_period);
  EXPECT_DOUBLE_EQ(p.blocked_timeout, defaults.blocked_timeout);
  EXPECT_DOUBLE_EQ(p.marker_period, defaults.marker_period);
  EXPECT_DOUBLE_EQ(p.diagnostic_period, defaults.diagnostic_period);
  EXPECT_DOUBLE_EQ(p.core.navigator.max_speed, 0.1);

  const MotorControlNodeParams m =
      readMotorControlNodeParams(shippedTree("motor_control"), "/motor_control");
  const MotorControlNodeParams mdefaults;
  EXPECT_EQ(m.bumper_topic, mdefaults.bumper_topic);
  EXPECT_DOUBLE_EQ(m.command_rate, mdefaults.command_rate);
  EXPECT_DOUBLE_EQ(m.diagnostic_period, mdefaults.diagnostic_period);
  EXPECT_DOUBLE_EQ(m.core.motor.safety.setpoint_timeout, 1.5);
}

TEST(PlannerParams, ErrorsNameTheKey) {
  {
    YAML::Node t = shippedTree("planner");
    t["ros"].remove("navigator_period");
    EXPECT_EQ(plannerError(t), "/planner/ros/navigator_period is missing");
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["navigator_period"] = "fast";
    EXPECT_EQ(plannerError(t), "/planner/ros/navigator_period must be a number");
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["navigator_period"] = true;
    EXPECT_EQ(plannerError(t), "/planner/ros/navigator_period must be a number");
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["navigator_period"] = -1.0;
    EXPECT_NE(plannerError(t).find("/planner/ros/navigator_period must be in ["),
              std::string::npos);
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["octomap_max_z"] = -1.0;  // below octomap_min_z
    EXPECT_NE(plannerError(t).find("/planner/ros/octomap_max_z must be in"), std::string::npos);
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["map_source"] = "laser";
    EXPECT_EQ(plannerError(t), "/planner/ros/map_source must be grid or octomap, not laser");
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["map_frame"] = 3;
    EXPECT_EQ(plannerError(t), "/planner/ros/map_frame must be a non-empty string");
  }
  {
    YAML::Node t = shippedTree("planner");
    t["ros"]["navigator_perod"] = 0.2;
    EXPECT_EQ(plannerError(t), "/planner/ros/navigator_perod is not a parameter of this node");
  }
  {
    YAML::Node t = shippedTree("planner");
    t.remove("ros");
    EXPECT_EQ(plannerError(t), "/planner/ros is missing (config/planner_ros.yaml)");
  }
  {
    // The core's sections go through the core's strict reader.
    YAML::Node t = shippedTree("planner");
    t["navigator"]["max_speed"] = "slow";
    EXPECT_EQ(plannerError(t), "/planner: navigator.max_speed has the wrong type");
    t = shippedTree("planner");
    t["navigator"].remove("max_speed");
    EXPECT_EQ(plannerError(t), "/planner: missing navigator.max_speed");
    t = shippedTree("planner");
    t["navigator"]["max_speed"] = -0.1;
    EXPECT_NE(plannerError(t).find("/planner: navigator.max_speed = -0.1"), std::string::npos);
  }
}

TEST(PlannerParams, ParameterServerTypesConvert) {
  // What the parameter server returns: ints where the YAML had "10", booleans, structs.
  XmlRpc::XmlRpcValue v;
  v["rate"] = 10;
  v["flag"] = true;
  v["name"] = std::string("map");
  v["x"] = 0.5;
  const YAML::Node y = toYaml(v);
  EXPECT_DOUBLE_EQ(y["rate"].as<double>(), 10.0);
  EXPECT_TRUE(y["flag"].as<bool>());
  EXPECT_EQ(y["name"].as<std::string>(), "map");
  EXPECT_DOUBLE_EQ(y["x"].as<double>(), 0.5);
}

}  // namespace
}  // namespace ros_adapter
}  // namespace planner_quadtree
