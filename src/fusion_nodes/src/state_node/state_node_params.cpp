#include "state_node_params.h"

#include "fusion_nodes/state/logical_sensor.h"

#include <fusion_core/state/state_fusion_config.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace fusion_nodes {
namespace {

[[noreturn]] void fail(const ParamSource& pnh, const std::string& key, const std::string& what) {
  throw std::runtime_error("parameter " + pnh.resolve(key) + " " + what);
}

double positive(const ParamSource& pnh, const std::string& key, double fallback) {
  const double v = pnh.param(key, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) fail(pnh, key, "must be a positive number");
  return v;
}

std::map<std::string, double> noiseEntries(const ParamSource& pnh, const std::string& key) {
  std::map<std::string, double> out;
  const ParamSource::Shape shape = pnh.shape(key);
  if (shape == ParamSource::Shape::kMissing) return out;
  if (shape != ParamSource::Shape::kMap) {
    fail(pnh, key, "must map state names (x, y, theta, theta_c, x_e, y_e, v, omega) to numbers");
  }
  static const std::vector<std::string> kStates{"x",   "y",   "theta", "theta_c",
                                                "x_e", "y_e", "v",     "omega"};
  for (const auto& entry : pnh.numberMap(key)) {
    if (std::find(kStates.begin(), kStates.end(), entry.first) == kStates.end()) {
      fail(pnh, key + "/" + entry.first,
           "is not a state (x, y, theta, theta_c, x_e, y_e, v, omega)");
    }
    if (!entry.second) fail(pnh, key + "/" + entry.first, "must be a number");
    out[entry.first] = *entry.second;
  }
  return out;
}

}  // namespace

StateNodeParams readStateNodeParams(const ParamSource& pnh, const std::string& name) {
  StateNodeParams p;
  p.sensor_type = pnh.param("sensor/type", "");
  if (p.sensor_type.empty())
    fail(pnh, "sensor/type", "is required (a state_sensor_plugins.xml class)");

  // Filter options shared by every node: fusion_core's state_fusion.yaml format.
  std::string filter_config;
  if (!pnh.get("filter_config", &filter_config) || filter_config.empty()) {
    fail(pnh, "filter_config", "is required (a fusion_core state_fusion.yaml)");
  }
  fusion_core::state::StateFusionConfig core;
  try {
    core = fusion_core::state::loadStateFusionConfig(filter_config);
  } catch (const std::exception& e) {
    throw std::runtime_error(filter_config + ": " + e.what());
  }
  fusion_core::state::NodeSpec& f = p.filter;
  f.name = name;
  f.process = core.process;
  f.options = core.node;
  p.cycle_period = core.listen_window;
  try {
    f.layout = fusion_core::state::parseExchangedLayout(pnh.param("layout", "thesis_shared"));
  } catch (const fusion_core::state::ConfigError& e) {
    fail(pnh, "layout", e.what());
  }
  f.variance = numberListParam(pnh, "measurement_variance", 0, true, {});
  const std::string source = pnh.param("covariance", "fixed");
  if (source == "fixed") {
    f.covariance.source = fusion_core::state::CovarianceSource::kFixed;
  } else if (source == "reading") {
    f.covariance.source = fusion_core::state::CovarianceSource::kReading;
  } else {
    fail(pnh, "covariance", "must be fixed or reading (got '" + source + "')");
  }
  // Sizes are checked against the model once the sensor gives it (checkNodeSpec).
  const auto vector = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  f.covariance.override_variance =
      vector(numberListParam(pnh, "covariance_override", 0, false, {}));
  f.covariance.floor_variance = vector(numberListParam(pnh, "covariance_floor", 0, false, {}));
  f.process_noise = noiseEntries(pnh, "process_noise");
  auto pose = numberListParam(pnh, "initial_pose", 3, false, {0.0, 0.0, 0.0});
  // A simulator world's start (world.yaml: start {x, y, yaw_deg}) instead of initial_pose.
  const std::string start_file = pnh.param("start_pose_file", "");
  if (!start_file.empty()) {
    try {
      const YAML::Node start = YAML::LoadFile(start_file)["start"];
      pose = {start["x"].as<double>(), start["y"].as<double>(),
              start["yaw_deg"].as<double>() * M_PI / 180.0};
    } catch (const YAML::Exception& e) {
      fail(pnh, "start_pose_file",
           "'" + start_file + "' has no start {x, y, yaw_deg}: " + std::string(e.what()));
    }
  }
  const auto variance =
      numberListParam(pnh, "initial_variance", 3, false, {1000.0, 1000.0, 1000.0});
  f.initial_pose = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  f.initial_covariance = Eigen::Vector3d(variance[0], variance[1], variance[2]).asDiagonal();
  f.default_variance = positive(pnh, "augmented_variance", 1000.0);
  f.options.assimilate_peers = pnh.param("assimilate_peers", true);

  p.map_frame = pnh.param("map_frame", p.map_frame);
  const std::string control = pnh.param("control/type", "increment");
  if (control == "increment") {
    p.control_source = ControlSource::kIncrement;
  } else if (control == "twist") {
    p.control_source = ControlSource::kTwist;
  } else if (control == "odometry") {
    p.control_source = ControlSource::kOdometry;
  } else if (control == "none") {
    p.control_source = ControlSource::kNone;
  } else {
    fail(pnh, "control/type", "must be increment, twist, odometry or none (got '" + control + "')");
  }
  p.control_topic = pnh.param("control/topic", p.control_topic);
  p.contributions_topic = pnh.param("contributions_topic", p.contributions_topic);
  p.estimates_topic = pnh.param("estimates_topic", p.estimates_topic);
  p.faults_topic = pnh.param("faults_topic", p.faults_topic);
  p.link_name = pnh.param("link_name", "");
  p.peer_timeout = positive(pnh, "peer_timeout", p.peer_timeout);
  p.sensor_timeout = positive(pnh, "sensor_timeout", p.sensor_timeout);
  p.diagnostic_period = positive(pnh, "diagnostic_period", p.diagnostic_period);
  return p;
}

}  // namespace fusion_nodes
