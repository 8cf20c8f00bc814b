// Parameters of the environment MAPS, read from config/environment_map.yaml (documented there,
// key by key): grid geometry and growth, the evidence geometry of the sonar cone and the vision
// scan, export, a-priori map and OctoMap settings. The per-cell network's parameters (sensor
// models, reading likelihoods, forgetting factors, evidence bound, default prior, occupied
// threshold) are issue 6a's config/environment_models.yaml (environment_models.h); the functions
// below combine both into the maps' parameters. Defaults reproduce the thesis robot: 10 cm cells,
// sonar 0.30-5 m with a 25 deg cone, vision 45 deg.
#pragma once

#include "fusion_core/environment/environment_models.h"
#include "fusion_core/environment/global_map.h"
#include "fusion_core/environment/local_map.h"
#include "fusion_core/environment/octomap_output.h"
#include "fusion_core/environment/range_evidence.h"
#include "fusion_core/environment/scan_evidence.h"
#include "fusion_core/environment/sonar_evidence.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fusion_core::environment {

class MapConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GridConfig {
  double resolution = 0.10;  // m
  double origin_x = 0.0;     // m, corner of cell (0, 0)
  double origin_y = 0.0;
  int growth_chunk_cells = 64;
  double max_extent = 1000.0;  // m from the origin on each axis; beyond, readings are refused
  std::int32_t maxExtentCells() const {
    return static_cast<std::int32_t>(std::ceil(max_extent / resolution));
  }
  GridGeometry geometry() const { return GridGeometry(resolution, origin_x, origin_y); }
};

// How one kind of sensor's readings cover cells (sonar cone, vision scan fan).
struct EvidenceGeometryConfig {
  double field_of_view = 25.0 * M_PI / 180.0;  // rad, full aperture
  double min_range = 0.30;                     // m
  double max_range = 5.0;                      // m
  double arc_thickness = 0.10;                 // m
  bool no_echo_is_free = true;
  bool free_space = true;
};

struct EnvironmentMapConfig {
  GridConfig grid;
  double free_threshold = 0.36;
  OccupancyExportMode export_mode = OccupancyExportMode::kTrinary;  // what amcl reads
  EvidenceGeometryConfig sonar;
  EvidenceGeometryConfig vision;
  PriorProbabilities prior_map;
  OctomapParams octomap;

  // The defaults of config/environment_map.yaml.
  static EnvironmentMapConfig thesisDefaults();

  // Global map: default prior, occupied threshold and prior forgetting from the models.
  GlobalMapParams globalParams(const EnvironmentModels& models) const;
  // A sensor's local map: evidence bound and that sensor's forgetting from the models.
  LocalMapParams localParams(const EnvironmentModels& models, const SensorSettings& sensor) const;
  // Evidence of a sensor: its reading likelihoods (models) with a kind's geometry (this file).
  RangeEvidenceParams evidenceParams(const EvidenceGeometryConfig& kind,
                                     const SensorSettings& sensor) const;
  // Evidence builders with the sensor's model tabulated over the kind's range and aperture.
  SonarEvidence sonarEvidence(const SensorSettings& sensor) const;
  VisionScanEvidence visionEvidence(const SensorSettings& sensor) const;
  // A reading with the sonar kind's limits (for drivers that report none, tests, benchmarks).
  RangeReading sonarReading(double range, const SensorPose& pose) const;
};

// Throws MapConfigError naming the key ("environment_map: sonar.max_range: must be > min_range").
EnvironmentMapConfig loadEnvironmentMapConfig(const std::string& path);
EnvironmentMapConfig parseEnvironmentMapConfig(const std::string& yaml_text);

#ifdef FUSION_CORE_ENVIRONMENT_MAP_CONFIG
// The version-controlled defaults (config/environment_map.yaml).
inline const char* defaultEnvironmentMapConfigPath() { return FUSION_CORE_ENVIRONMENT_MAP_CONFIG; }
#endif

}  // namespace fusion_core::environment
