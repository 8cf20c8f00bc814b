#include "fusion_core/environment/environment_models.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fusion_core::environment {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw EnvironmentConfigError("environment models: " + where + ": " + what);
}

double number(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) fail(where, "expected a number");
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    fail(where, "expected a number, got '" + node.Scalar() + "'");
  }
}

double number(const YAML::Node& map, const std::string& key, double fallback,
              const std::string& where) {
  const YAML::Node node = map[key];
  if (!node) return fallback;
  return number(node, where + "." + key);
}

std::vector<double> numbers(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence()) fail(where, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(number(node[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::vector<double>> matrix(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence()) fail(where, "expected a list of rows (one per range)");
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(numbers(node[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

Likelihood likelihood(const YAML::Node& map, const std::string& key, Likelihood fallback,
                      const std::string& where) {
  const YAML::Node node = map[key];
  if (!node) return fallback;
  const std::vector<double> v = numbers(node, where + "." + key);
  if (v.size() != 2) fail(where + "." + key, "expected [lambda(occupied), lambda(free)]");
  return {v[0], v[1]};
}

ForgettingFactor forgetting(const YAML::Node& map, const std::string& where) {
  ForgettingFactor f;  // disabled
  const YAML::Node node = map["forgetting"];
  if (!node || node.IsNull()) return f;
  if (!node.IsMap()) fail(where + ".forgetting", "expected {time_constant_s, period_s}");
  f.time_constant = number(node, "time_constant_s", f.time_constant, where + ".forgetting");
  f.period = number(node, "period_s", f.period, where + ".forgetting");
  if (!(f.time_constant > 0.0))
    fail(where + ".forgetting.time_constant_s",
         "must be > 0 (.inf disables forgetting), got " + std::to_string(f.time_constant));
  if (!(f.period > 0.0) || !std::isfinite(f.period))
    fail(where + ".forgetting.period_s", "must be finite and > 0, got " + std::to_string(f.period));
  return f;
}

DecayingReliability decaying(const YAML::Node& node, DecayingReliability r,
                             const std::string& where) {
  r.hit_near = number(node, "hit_near", r.hit_near, where);
  r.false_alarm_near = number(node, "false_alarm_near", r.false_alarm_near, where);
  r.half_range = number(node, "half_range_m", r.half_range, where);
  r.exponent = number(node, "exponent", r.exponent, where);
  r.angular_sigma = number(node, "angular_sigma_deg", r.angular_sigma / kDegree, where) * kDegree;
  r.field_of_view = number(node, "field_of_view_deg", r.field_of_view / kDegree, where) * kDegree;
  return r;
}

SensorSettings sensor(const std::string& name, const YAML::Node& node) {
  const std::string where = "sensors." + name;
  if (!node.IsMap()) fail(where, "expected a map");
  SensorSettings s;
  s.name = name;
  if (!node["model"] || !node["model"].IsScalar()) fail(where + ".model", "missing");
  s.kind = node["model"].Scalar();
  const Likelihood positive = likelihood(node, "positive_reading", {0.7, 0.2}, where);
  const Likelihood negative = likelihood(node, "negative_reading", {0.2, 0.7}, where);
  try {
    if (s.kind == "sonar") {
      s.model = std::make_shared<SonarModel>(decaying(node, defaultSonarReliability(), where),
                                             positive, negative);
    } else if (s.kind == "vision") {
      s.model = std::make_shared<VisionModel>(decaying(node, defaultVisionReliability(), where),
                                              positive, negative);
    } else if (s.kind == "tabulated") {
      ReliabilityTable t;
      t.ranges = numbers(node["ranges_m"], where + ".ranges_m");
      t.angles = numbers(node["angles_deg"], where + ".angles_deg");
      for (double& a : t.angles) a *= kDegree;
      t.hit = matrix(node["hit"], where + ".hit");
      t.false_alarm = matrix(node["false_alarm"], where + ".false_alarm");
      t.field_of_view = number(node, "field_of_view_deg", 360.0, where) * kDegree;
      s.model = std::make_shared<TabulatedSensorModel>(std::move(t), positive, negative);
    } else {
      fail(where + ".model", "'" + s.kind + "' is not one of sonar, vision, tabulated");
    }
  } catch (const std::invalid_argument& e) {
    fail(where, e.what());
  }
  s.forgetting = forgetting(node, where);
  return s;
}

EnvironmentModels fromYaml(const YAML::Node& root) {
  if (!root.IsMap()) fail("top level", "expected a map");
  EnvironmentModels m;
  m.evidence_bound = static_cast<float>(number(root, "evidence_bound", m.evidence_bound, "top"));
  if (!(m.evidence_bound > 0.0f))
    fail("evidence_bound",
         "must be > 0 (.inf disables it), got " + std::to_string(m.evidence_bound));
  m.occupied_threshold = number(root, "occupied_threshold", m.occupied_threshold, "top");
  if (!(m.occupied_threshold > 0.0 && m.occupied_threshold < 1.0))
    fail("occupied_threshold", "must be in (0, 1), got " + std::to_string(m.occupied_threshold));
  if (const YAML::Node prior = root["prior"]) {
    if (!prior.IsMap()) fail("prior", "expected a map");
    m.prior_occupied = number(prior, "occupied", m.prior_occupied, "prior");
    if (!(m.prior_occupied >= 0.0 && m.prior_occupied <= 1.0))
      fail("prior.occupied", "must be in [0, 1], got " + std::to_string(m.prior_occupied));
    m.prior_forgetting = forgetting(prior, "prior");
  }
  const YAML::Node sensors = root["sensors"];
  if (!sensors || !sensors.IsMap() || sensors.size() == 0)
    fail("sensors", "expected a non-empty map name -> model");
  for (const auto& entry : sensors) m.sensors.push_back(sensor(entry.first.Scalar(), entry.second));
  return m;
}

}  // namespace

const SensorSettings& EnvironmentModels::sensor(const std::string& name) const {
  for (const SensorSettings& s : sensors)
    if (s.name == name) return s;
  throw EnvironmentConfigError("environment models: no sensor named '" + name + "'");
}

EnvironmentModels parseEnvironmentModels(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw EnvironmentConfigError(std::string("environment models: malformed YAML: ") + e.what());
  }
  return fromYaml(root);
}

EnvironmentModels loadEnvironmentModels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw EnvironmentConfigError("environment models: cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseEnvironmentModels(text.str());
  } catch (const EnvironmentConfigError& e) {
    throw EnvironmentConfigError(std::string(e.what()) + " (in " + path + ")");
  }
}

}  // namespace fusion_core::environment
