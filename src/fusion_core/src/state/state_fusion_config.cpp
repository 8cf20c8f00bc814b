#include "fusion_core/state/state_fusion_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace fusion_core {
namespace state {

StateFusionConfig StateFusionConfig::thesisDefaults() {
  StateFusionConfig c;
  c.compass.measurement_variance = {M_PI / 180.0};
  c.compass.process_noise = {{"theta", 20.0}};
  c.beacon.measurement_variance = {0.01, 0.01, 0.01};
  c.beacon.process_noise = {{"x", 14.0}, {"y", 14.0}, {"theta", 4.0}};
  c.odometer.measurement_variance = {0.2, 0.2, 0.2};
  c.odometer.process_noise = {{"theta", 2.0}, {"x_e", 8.0}, {"y_e", 8.0}};
  c.node.internal_gate = ChiSquareGate(c.internal_confidence);
  c.node.external_gate = ChiSquareGate(c.external_confidence);
  RobotFilterConfig& r = c.robot;
  r.process_noise_density = {{"x", 0.0}, {"y", 0.0}, {"theta", 0.0}, {"v", 0.25}, {"omega", 0.25}};
  r.process.speed_noise_density = 0.01;
  r.process.turn_rate_noise_density = 0.01;
  r.initial_variance = {{"x", 1.0}, {"y", 1.0}, {"theta", 1.0}, {"v", 1.0}, {"omega", 1.0}};
  r.measurements[MeasurementKind::kPlanarPose] = {
      {0.01, 0.01, 0.01}, CovarianceSource::kReading, {}, {1e-6, 1e-6, 1e-6}};
  r.measurements[MeasurementKind::kYaw] = {{0.01}, CovarianceSource::kReading, {}, {1e-6}};
  r.measurements[MeasurementKind::kYawRate] = {{1e-4}, CovarianceSource::kReading, {}, {1e-8}};
  r.measurements[MeasurementKind::kBodyVelocity] = {
      {0.01, 0.01}, CovarianceSource::kReading, {}, {1e-6, 1e-8}};
  r.measurements[MeasurementKind::kGnssPosition] = {
      {4.0, 4.0}, CovarianceSource::kReading, {}, {0.01, 0.01}};
  return c;
}

const char* measurementKindName(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::kPlanarPose:
      return "planar_pose";
    case MeasurementKind::kYaw:
      return "yaw";
    case MeasurementKind::kYawRate:
      return "yaw_rate";
    case MeasurementKind::kBodyVelocity:
      return "body_velocity";
    case MeasurementKind::kGnssPosition:
      return "gnss_position";
    case MeasurementKind::kCompass:
      return "compass";
    case MeasurementKind::kOdometer:
      return "odometer";
    case MeasurementKind::kBeaconRanges:
      return "beacon_ranges";
  }
  return "unknown";
}

namespace {

// The value under key, or an undefined node (also when node itself is missing).
YAML::Node child(const YAML::Node& node, const std::string& key) {
  if (!node || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node[key];
}

template <typename T>
T read(const YAML::Node& node, const std::string& key, const T& fallback,
       const std::string& where) {
  const YAML::Node value = child(node, key);
  if (!value) return fallback;
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where + key + ": wrong type");
  }
}

double positive(const YAML::Node& node, const std::string& key, double fallback,
                const std::string& where) {
  const double v = read<double>(node, key, fallback, where);
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw ConfigError(where + key + " must be positive and finite, got " + std::to_string(v));
  }
  return v;
}

double confidence(const YAML::Node& node, const std::string& key, double fallback,
                  const std::string& where) {
  const double v = read<double>(node, key, fallback, where);
  if (!(v > 0.0 && v <= 1.0)) {
    throw ConfigError(where + key + " must be in (0, 1], got " + std::to_string(v));
  }
  return v;
}

template <typename E>
E choice(const YAML::Node& node, const std::string& key, E fallback,
         const std::map<std::string, E>& options, const std::string& where) {
  const YAML::Node value = child(node, key);
  if (!value) return fallback;
  const std::string s = read<std::string>(node, key, "", where);
  const auto it = options.find(s);
  if (it == options.end()) {
    std::string allowed;
    for (const auto& o : options) allowed += (allowed.empty() ? "" : ", ") + o.first;
    throw ConfigError(where + key + ": '" + s + "' is not one of " + allowed);
  }
  return it->second;
}

Eigen::Vector2d point(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != 2) {
    throw ConfigError(where + ": expected [x, y]");
  }
  return Eigen::Vector2d(node[0].as<double>(), node[1].as<double>());
}

void readSensor(const YAML::Node& node, const std::string& where, std::size_t dim,
                SensorConfig& sensor) {
  if (!node) return;
  if (const YAML::Node r = child(node, "measurement_variance")) {
    std::vector<double> v;
    try {
      v = r.as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where + "measurement_variance: expected a list of numbers");
    }
    if (v.size() != dim) {
      throw ConfigError(where + "measurement_variance: expected " + std::to_string(dim) +
                        " values");
    }
    for (double x : v) {
      if (!(x > 0.0) || !std::isfinite(x)) {
        throw ConfigError(where + "measurement_variance: values must be positive");
      }
    }
    sensor.measurement_variance = v;
  }
  if (const YAML::Node q = child(node, "process_noise")) {
    if (!q.IsMap()) throw ConfigError(where + "process_noise: expected a map state -> Q");
    static const std::vector<std::string> kStates{"x", "y", "theta", "theta_c", "x_e", "y_e"};
    sensor.process_noise.clear();
    for (const auto& entry : q) {
      const std::string name = entry.first.as<std::string>();
      if (std::find(kStates.begin(), kStates.end(), name) == kStates.end()) {
        throw ConfigError(where + "process_noise: unknown state '" + name + "'");
      }
      const double v = entry.second.as<double>();
      if (!(v >= 0.0) || !std::isfinite(v)) {
        throw ConfigError(where + "process_noise." + name + " must be >= 0");
      }
      sensor.process_noise[name] = v;
    }
  }
}

std::vector<double> numbers(const YAML::Node& node, const std::string& where) {
  try {
    return node.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where + ": expected a list of numbers");
  }
}

// A map state name -> non-negative value over the given names.
void readStateMap(const YAML::Node& node, const std::string& where,
                  const std::vector<std::string>& names, std::map<std::string, double>& out) {
  if (!node) return;
  if (!node.IsMap()) throw ConfigError(where + ": expected a map name -> value");
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw ConfigError(where + ": unknown name '" + name + "'");
    }
    double v = 0.0;
    try {
      v = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where + "." + name + ": wrong type");
    }
    if (!(v >= 0.0) || !std::isfinite(v)) throw ConfigError(where + "." + name + " must be >= 0");
    out[name] = v;
  }
}

std::size_t componentCount(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::kPlanarPose:
      return 3;
    case MeasurementKind::kBodyVelocity:
    case MeasurementKind::kGnssPosition:
      return 2;
    default:
      return 1;
  }
}

void readMeasurementNoise(const YAML::Node& node, const std::string& where, MeasurementKind kind,
                          MeasurementNoiseConfig& out) {
  if (!node) return;
  const std::size_t m = componentCount(kind);
  if (const YAML::Node v = child(node, "variance")) out.variance = numbers(v, where + "variance");
  if (out.variance.size() != m) {
    throw ConfigError(where + "variance: expected " + std::to_string(m) + " values");
  }
  for (double x : out.variance) {
    if (!(x > 0.0) || !std::isfinite(x)) throw ConfigError(where + "variance: values must be > 0");
  }
  out.source = choice<CovarianceSource>(
      node, "covariance", out.source,
      {{"reading", CovarianceSource::kReading}, {"fixed", CovarianceSource::kFixed}}, where);
  if (const YAML::Node v = child(node, "override")) {
    out.override_variance = numbers(v, where + "override");
  }
  if (const YAML::Node v = child(node, "floor")) out.floor_variance = numbers(v, where + "floor");
  CovariancePolicy policy;
  policy.override_variance = Eigen::Map<const Eigen::VectorXd>(
      out.override_variance.data(), static_cast<Eigen::Index>(out.override_variance.size()));
  policy.floor_variance = Eigen::Map<const Eigen::VectorXd>(
      out.floor_variance.data(), static_cast<Eigen::Index>(out.floor_variance.size()));
  const std::string error = checkCovariancePolicy(policy, static_cast<int>(m));
  if (!error.empty()) throw ConfigError(where + error);
}

void readRobot(const YAML::Node& node, RobotFilterConfig& r) {
  if (!node) return;
  const std::string where = "robot.";
  r.layout = choice<StateLayoutChoice>(
      node, "state_layout", r.layout,
      {{"unicycle", StateLayoutChoice::kUnicycle}, {"velocity", StateLayoutChoice::kVelocity}},
      where);
  const YAML::Node process = child(node, "process");
  r.process.noise_scaling = choice<NoiseScaling>(process, "noise_scaling", r.process.noise_scaling,
                                                 {{"integrated", NoiseScaling::kIntegrated},
                                                  {"dt_squared", NoiseScaling::kDtSquared},
                                                  {"dt", NoiseScaling::kDt}},
                                                 where + "process.");
  const std::vector<std::string> states{"x", "y", "theta", "v", "omega"};
  readStateMap(child(process, "noise_density"), where + "process.noise_density", states,
               r.process_noise_density);
  std::map<std::string, double> control{{"speed", r.process.speed_noise_density},
                                        {"turn_rate", r.process.turn_rate_noise_density}};
  readStateMap(child(process, "control_noise_density"), where + "process.control_noise_density",
               {"speed", "turn_rate"}, control);
  r.process.speed_noise_density = control["speed"];
  r.process.turn_rate_noise_density = control["turn_rate"];
  readStateMap(child(process, "initial_variance"), where + "process.initial_variance", states,
               r.initial_variance);
  for (const auto& entry : r.initial_variance) {
    if (!(entry.second > 0.0)) {
      throw ConfigError(where + "process.initial_variance." + entry.first + " must be > 0");
    }
  }
  const YAML::Node measurements = child(node, "measurements");
  for (auto& entry : r.measurements) {
    const std::string name = measurementKindName(entry.first);
    readMeasurementNoise(child(measurements, name), where + "measurements." + name + ".",
                         entry.first, entry.second);
  }
  if (measurements && measurements.IsMap()) {
    for (const auto& entry : measurements) {
      const std::string name = entry.first.as<std::string>();
      bool known = false;
      for (const auto& m : r.measurements) known = known || name == measurementKindName(m.first);
      if (!known) throw ConfigError(where + "measurements: unknown model '" + name + "'");
    }
  }
  if (const YAML::Node datum = child(node, "gnss_datum")) {
    if (datum.IsScalar() && datum.as<std::string>() == "first_fix") {
      r.gnss_datum_from_first_fix = true;
    } else {
      const std::vector<double> v = numbers(datum, where + "gnss_datum");
      GeodeticPoint p;
      if (v.size() == 3) p = GeodeticPoint{v[0], v[1], v[2]};
      if (v.size() != 3 || !isValidGeodetic(p)) {
        throw ConfigError(where +
                          "gnss_datum: expected first_fix or [latitude deg, longitude deg, "
                          "altitude m]");
      }
      r.gnss_datum = p;
      r.gnss_datum_from_first_fix = false;
    }
  }
}

StateFusionConfig fromYaml(const YAML::Node& root) {
  StateFusionConfig c = StateFusionConfig::thesisDefaults();
  c.variant = choice<ModelVariant>(
      root, "model_variant", c.variant,
      {{"shared", ModelVariant::kShared}, {"per_sensor", ModelVariant::kPerSensor}}, "");
  const YAML::Node process = child(root, "process");
  c.process.compass_time_constant =
      positive(process, "compass_time_constant", c.process.compass_time_constant, "process.");
  c.process.compass_discretisation = choice<CompassDiscretisation>(
      process, "compass_discretisation", c.process.compass_discretisation,
      {{"euler", CompassDiscretisation::kEuler},
       {"exact", CompassDiscretisation::kExact},
       {"literal", CompassDiscretisation::kLiteral}},
      "process.");
  c.process.bias_model = choice<BiasModel>(
      process, "bias_model", c.process.bias_model,
      {{"random_walk", BiasModel::kRandomWalk}, {"literal", BiasModel::kLiteral}}, "process.");
  c.process.noise_scaling = choice<NoiseScaling>(process, "noise_scaling", c.process.noise_scaling,
                                                 {{"dt_squared", NoiseScaling::kDtSquared},
                                                  {"dt", NoiseScaling::kDt},
                                                  {"integrated", NoiseScaling::kIntegrated}},
                                                 "process.");
  c.initial_variance = positive(process, "initial_variance", c.initial_variance, "process.");

  const YAML::Node validation = child(root, "validation");
  c.internal_confidence =
      confidence(validation, "internal_confidence", c.internal_confidence, "validation.");
  c.external_confidence =
      confidence(validation, "external_confidence", c.external_confidence, "validation.");
  c.node.external_validation = choice<ExternalValidationMethod>(
      validation, "external_method", c.node.external_validation,
      {{"new", ExternalValidationMethod::kNew},
       {"rao", ExternalValidationMethod::kRao},
       {"rao_simplified", ExternalValidationMethod::kRaoSimplified},
       {"none", ExternalValidationMethod::kNone}},
      "validation.");
  c.node.accept_untestable = choice<bool>(validation, "rao_untestable", c.node.accept_untestable,
                                          {{"accept", true}, {"reject", false}}, "validation.");
  c.node.internal_gate = ChiSquareGate(c.internal_confidence);
  c.node.external_gate = ChiSquareGate(c.external_confidence);

  const YAML::Node timing = child(root, "timing");
  c.node.epsilon = read<double>(timing, "epsilon", c.node.epsilon, "timing.");
  if (!(c.node.epsilon >= 0.0)) throw ConfigError("timing.epsilon must be >= 0");
  c.node.accept_delay = read<double>(timing, "accept_delay", c.node.accept_delay, "timing.");
  if (!(c.node.accept_delay >= 0.0)) throw ConfigError("timing.accept_delay must be >= 0");
  c.node.late_reading_stamp = choice<LateReadingStamp>(
      timing, "late_reading_stamp", c.node.late_reading_stamp,
      {{"request", LateReadingStamp::kRequest}, {"observation", LateReadingStamp::kObservation}},
      "timing.");
  c.listen_window = positive(timing, "listen_window", c.listen_window, "timing.");
  c.node.future_tolerance =
      read<double>(timing, "future_tolerance", c.node.future_tolerance, "timing.");
  if (!(c.node.future_tolerance >= 0.0)) throw ConfigError("timing.future_tolerance must be >= 0");

  const YAML::Node selection = child(root, "selection");
  c.selection = choice<SelectionRule>(selection, "rule", c.selection,
                                      {{"min_det", SelectionRule::kMinDeterminant},
                                       {"bhattacharyya", SelectionRule::kBhattacharyya}},
                                      "selection.");
  c.selection_max_age = positive(selection, "max_age", c.selection_max_age, "selection.");

  c.centralized_noise =
      choice<CentralizedNoise>(child(root, "centralized"), "process_noise", c.centralized_noise,
                               {{"sum", CentralizedNoise::kSum},
                                {"beacon", CentralizedNoise::kBeacon},
                                {"compass", CentralizedNoise::kCompass},
                                {"odometer", CentralizedNoise::kOdometer}},
                               "centralized.");
  c.shared_model_uses_central_noise =
      choice<bool>(child(root, "process"), "shared_model_noise", c.shared_model_uses_central_noise,
                   {{"centralized", true}, {"per_sensor", false}}, "process.");

  const YAML::Node sensors = child(root, "sensors");
  readSensor(child(sensors, "compass"), "sensors.compass.", 1, c.compass);
  readSensor(child(sensors, "odometer"), "sensors.odometer.", 3, c.odometer);
  const YAML::Node beacon = child(sensors, "beacon");
  readSensor(beacon, "sensors.beacon.", 3, c.beacon);
  c.beacon_model = choice<BeaconModel>(
      beacon, "model", c.beacon_model,
      {{"pose", BeaconModel::kPose}, {"ranges", BeaconModel::kRanges}}, "sensors.beacon.");
  c.beacon_range_variance =
      positive(beacon, "range_variance", c.beacon_range_variance, "sensors.beacon.");
  for (const char* key : {"receivers", "emitters"}) {
    const YAML::Node list = child(beacon, key);
    if (!list) continue;
    if (!list.IsSequence() || list.size() != 2) {
      throw ConfigError(std::string("sensors.beacon.") + key + ": expected two [x, y] points");
    }
    auto& target =
        std::string(key) == "receivers" ? c.beacon_geometry.receivers : c.beacon_geometry.emitters;
    for (std::size_t i = 0; i < 2; ++i) {
      target[i] = point(list[i], std::string("sensors.beacon.") + key);
    }
  }
  c.beacon_geometry.height =
      read<double>(beacon, "emitter_height", c.beacon_geometry.height, "sensors.beacon.");
  readRobot(child(root, "robot"), c.robot);
  return c;
}

}  // namespace

StateFusionConfig parseStateFusionConfig(const std::string& yaml_text) {
  try {
    return fromYaml(YAML::Load(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string("state fusion config: ") + e.what());
  }
}

StateFusionConfig loadStateFusionConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read " + path + ": " + e.what());
  }
  try {
    return fromYaml(root);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

}  // namespace state
}  // namespace fusion_core
