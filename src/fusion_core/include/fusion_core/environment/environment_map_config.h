// Parameters of the environment maps, read from config/environment_map.yaml (documented there,
// key by key). Defaults reproduce the thesis robot: 10 cm cells, occupied threshold 0.64, sonar
// 0.30-5 m with a 25 deg cone, reading likelihoods (0.7, 0.2) / (0.2, 0.7).
#pragma once

#include "fusion_core/environment/global_map.h"
#include "fusion_core/environment/local_map.h"
#include "fusion_core/environment/octomap_output.h"
#include "fusion_core/environment/range_evidence.h"

#include <stdexcept>
#include <string>

namespace fusion_core::environment {

class EnvironmentConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GridConfig {
  double resolution = 0.10;  // m
  double origin_x = 0.0;     // m, corner of cell (0, 0)
  double origin_y = 0.0;
  int growth_chunk_cells = 64;
  GridGeometry geometry() const { return GridGeometry(resolution, origin_x, origin_y); }
};

// One kind of environment sensor (sonar ring, vision).
struct SensorKindConfig {
  RangeEvidenceParams evidence;
  LocalMapParams local_map;
  double field_of_view = 25.0 * M_PI / 180.0;  // rad, full aperture (sonar cone; vision fan)
  double min_range = 0.30;                     // m
  double max_range = 5.0;                      // m
};

struct EnvironmentMapConfig {
  GridConfig grid;
  GlobalMapParams global;
  SensorKindConfig sonar;
  SensorKindConfig vision;
  PriorProbabilities prior_map;
  OctomapParams octomap;

  // The defaults of config/environment_map.yaml.
  static EnvironmentMapConfig thesisDefaults();
  GlobalMapParams globalParams() const;  // global with the grid's growth chunk
  LocalMapParams localParams(const SensorKindConfig& kind) const;
};

// Throws EnvironmentConfigError naming the key ("sonar.max_range must be > min_range ...").
EnvironmentMapConfig loadEnvironmentMapConfig(const std::string& path);
EnvironmentMapConfig parseEnvironmentMapConfig(const std::string& yaml_text);

}  // namespace fusion_core::environment
