#include "fusion_core/environment/environment_map_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace fusion_core::environment {

namespace {

constexpr double kDegree = M_PI / 180.0;

// Reads one section; every key must be known (a typo is an error, not a silent default).
class Section {
 public:
  Section(const YAML::Node& root, const std::string& name, std::set<std::string> keys)
      : node_(root[name]), name_(name), keys_(std::move(keys)) {
    if (!node_) return;
    if (!node_.IsMap()) fail("", "must be a map");
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!keys_.count(key)) fail(key, "unknown key");
    }
  }

  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    if (!node_ || !node_[key]) return fallback;
    try {
      return node_[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "wrong type");
    }
    return fallback;
  }
  bool isNull(const std::string& key) const { return node_ && node_[key] && node_[key].IsNull(); }
  bool has(const std::string& key) const { return node_ && node_[key]; }

  double positive(const std::string& key, double fallback) const {
    const double v = get<double>(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be positive and finite");
    return v;
  }
  double nonNegative(const std::string& key, double fallback) const {
    const double v = get<double>(key, fallback);
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "must be >= 0 and finite");
    return v;
  }
  double probability(const std::string& key, double fallback) const {
    const double v = get<double>(key, fallback);
    if (!(v > 0.0 && v < 1.0)) fail(key, "must be in (0, 1)");
    return v;
  }
  Likelihood likelihood(const std::string& key, const Likelihood& fallback) const {
    const auto v = get<std::vector<double>>(key, {fallback.occupied, fallback.free});
    if (v.size() != 2 || !(v[0] > 0.0) || !(v[1] > 0.0) || !std::isfinite(v[0]) ||
        !std::isfinite(v[1])) {
      fail(key, "must be [lambda_occupied, lambda_free], both positive");
    }
    return {v[0], v[1]};
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw MapConfigError("environment_map: " + name_ + (key.empty() ? "" : "." + key) + ": " + why);
  }

 private:
  YAML::Node node_;
  std::string name_;
  std::set<std::string> keys_;
};

EvidenceGeometryConfig readGeometry(const YAML::Node& root, const std::string& name,
                                    const EvidenceGeometryConfig& d) {
  const Section s(root, name,
                  {"field_of_view", "min_range", "max_range", "arc_thickness", "no_echo_is_free",
                   "free_space"});
  EvidenceGeometryConfig c = d;
  const double fov_deg = s.positive("field_of_view", d.field_of_view / kDegree);
  if (fov_deg > 360.0) s.fail("field_of_view", "must be <= 360 deg");
  c.field_of_view = fov_deg * kDegree;
  c.min_range = s.nonNegative("min_range", d.min_range);
  c.max_range = s.positive("max_range", d.max_range);
  if (!(c.max_range > c.min_range)) s.fail("max_range", "must be > min_range");
  c.arc_thickness = s.nonNegative("arc_thickness", d.arc_thickness);
  c.no_echo_is_free = s.get<bool>("no_echo_is_free", d.no_echo_is_free);
  c.free_space = s.get<bool>("free_space", d.free_space);
  return c;
}

}  // namespace

EnvironmentMapConfig EnvironmentMapConfig::thesisDefaults() {
  EnvironmentMapConfig c;
  c.vision.field_of_view = 45.0 * kDegree;
  c.vision.max_range = 10.0;
  c.vision.no_echo_is_free = false;
  return c;
}

GlobalMapParams EnvironmentMapConfig::globalParams(const EnvironmentModels& models) const {
  GlobalMapParams p;
  p.default_prior = models.prior_occupied;
  p.occupied_threshold = models.occupied_threshold;
  p.free_threshold = free_threshold;
  p.prior_forgetting = models.prior_forgetting;
  p.growth_chunk_cells = grid.growth_chunk_cells;
  p.max_extent_cells = grid.maxExtentCells();
  p.export_mode = export_mode;
  return p;
}

LocalMapParams EnvironmentMapConfig::localParams(const EnvironmentModels& models,
                                                 const SensorSettings& sensor) const {
  LocalMapParams p;
  p.evidence_bound = models.evidence_bound;
  p.forgetting = sensor.forgetting;
  p.growth_chunk_cells = grid.growth_chunk_cells;
  p.max_extent_cells = grid.maxExtentCells();
  return p;
}

RangeEvidenceParams EnvironmentMapConfig::evidenceParams(const EvidenceGeometryConfig& kind,
                                                         const SensorSettings& sensor) const {
  RangeEvidenceParams p;
  p.occupied = sensor.model->positiveReading();
  p.free = sensor.model->negativeReading();
  p.arc_thickness = kind.arc_thickness;
  p.no_echo_is_free = kind.no_echo_is_free;
  p.free_space = kind.free_space;
  return p;
}

SonarEvidence EnvironmentMapConfig::sonarEvidence(const SensorSettings& sensor) const {
  return SonarEvidence(
      evidenceParams(sonar, sensor),
      ReliabilityLookup::fromModel(sensor.model, sonar.max_range + sonar.arc_thickness,
                                   0.5 * sonar.field_of_view));
}

VisionScanEvidence EnvironmentMapConfig::visionEvidence(const SensorSettings& sensor) const {
  return VisionScanEvidence(
      evidenceParams(vision, sensor),
      ReliabilityLookup::fromModel(sensor.model, vision.max_range + vision.arc_thickness,
                                   0.5 * vision.field_of_view));
}

RangeReading EnvironmentMapConfig::sonarReading(double range, const SensorPose& pose) const {
  RangeReading r;
  r.range = range;
  r.field_of_view = sonar.field_of_view;
  r.min_range = sonar.min_range;
  r.max_range = sonar.max_range;
  r.pose = pose;
  return r;
}

EnvironmentMapConfig parseEnvironmentMapConfig(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw MapConfigError(std::string("environment_map: YAML error: ") + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw MapConfigError("environment_map: top level must be a map");
  const std::set<std::string> sections{"grid", "map", "sonar", "vision", "prior_map", "octomap"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!sections.count(key)) throw MapConfigError("environment_map: unknown section " + key);
  }
  EnvironmentMapConfig c = EnvironmentMapConfig::thesisDefaults();

  const Section grid(root, "grid", {"resolution", "origin", "growth_chunk_cells", "max_extent"});
  c.grid.resolution = grid.positive("resolution", c.grid.resolution);
  const auto origin = grid.get<std::vector<double>>("origin", {c.grid.origin_x, c.grid.origin_y});
  if (origin.size() != 2 || !std::isfinite(origin[0]) || !std::isfinite(origin[1])) {
    grid.fail("origin", "must be [x, y], finite");
  }
  c.grid.origin_x = origin[0];
  c.grid.origin_y = origin[1];
  c.grid.growth_chunk_cells = grid.get<int>("growth_chunk_cells", c.grid.growth_chunk_cells);
  if (c.grid.growth_chunk_cells < 1 || c.grid.growth_chunk_cells > 4096) {
    grid.fail("growth_chunk_cells", "must be in [1, 4096]");
  }
  c.grid.max_extent = grid.positive("max_extent", c.grid.max_extent);
  if (c.grid.max_extent / c.grid.resolution > 1.0e9) grid.fail("max_extent", "more than 1e9 cells");

  const Section map(root, "map", {"free_threshold", "export_mode"});
  c.free_threshold = map.probability("free_threshold", c.free_threshold);
  if (map.has("export_mode")) {
    const std::string mode = map.get<std::string>("export_mode", "");
    if (mode == "probability") {
      c.export_mode = OccupancyExportMode::kProbability;
    } else if (mode == "trinary") {
      c.export_mode = OccupancyExportMode::kTrinary;
    } else if (mode == "scale") {
      c.export_mode = OccupancyExportMode::kScale;
    } else {
      map.fail("export_mode", "must be trinary, scale or probability, got " + mode);
    }
  }

  c.sonar = readGeometry(root, "sonar", c.sonar);
  c.vision = readGeometry(root, "vision", c.vision);

  const Section prior(root, "prior_map", {"occupied", "free", "unknown"});
  c.prior_map.occupied = prior.probability("occupied", c.prior_map.occupied);
  c.prior_map.free = prior.probability("free", c.prior_map.free);
  if (prior.has("unknown") && !prior.isNull("unknown")) {
    c.prior_map.unknown = prior.probability("unknown", 0.5);
  }

  const Section octo(root, "octomap", {"z", "include_free"});
  c.octomap.z = octo.get<double>("z", c.octomap.z);
  if (!std::isfinite(c.octomap.z)) octo.fail("z", "must be finite");
  c.octomap.include_free = octo.get<bool>("include_free", c.octomap.include_free);
  return c;
}

EnvironmentMapConfig loadEnvironmentMapConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MapConfigError("environment_map: cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseEnvironmentMapConfig(text.str());
  } catch (const MapConfigError& e) {
    throw MapConfigError(path + ": " + e.what());
  }
}

}  // namespace fusion_core::environment
