#pragma once
// Reads a state-fusion node's parameters (config/state_fusion_nodes.yaml, documented there)
// once, into one struct, from the parameter server (the nodes) or the YAML file (the offline
// tool). A bad value is an std::runtime_error naming the parameter.

#include <string>

#include "fusion_nodes/state/param_source.h"
#include "fusion_nodes/state/state_filter.h"

namespace fusion_nodes {

enum class ControlSource { kIncrement, kTwist, kOdometry, kNone };

struct StateNodeParams {
  std::string sensor_type;  // pluginlib class of the logical sensor (state_sensor_plugins.xml)
  // The filter; its model comes from the sensor once it is initialised.
  fusion_core::state::NodeSpec filter;
  double cycle_period = 0.05;  // s, listen window: assimilate, then publish the estimate
  std::string map_frame = "map";
  ControlSource control_source = ControlSource::kIncrement;
  std::string control_topic = "odometry/increment";
  std::string contributions_topic = "contributions";
  std::string estimates_topic = "estimates";
  std::string faults_topic = "sim/faults";
  std::string link_name;           // this node's link in sim/faults (empty: links are ignored)
  double peer_timeout = 2.0;       // s without a peer contribution: STATUS_ISOLATED
  double sensor_timeout = 5.0;     // s without an own reading: STATUS_NO_SENSOR
  double diagnostic_period = 1.0;  // s
};

// name: the logical sensor's name (the contributions' sender).
StateNodeParams readStateNodeParams(const ParamSource& pnh, const std::string& name);

}  // namespace fusion_nodes
