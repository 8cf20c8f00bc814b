// Parameters of the environment fusion (thesis chapter 4), read from
// config/environment_models.yaml: the sensors' models (sensor_model.h), the per-sensor and prior
// forgetting factors (forgetting.h), the evidence bound and the default prior. Every key is
// documented in that file.
#pragma once

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/sensor_model.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fusion_core::environment {

class EnvironmentConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SensorSettings {
  std::string name;                          // key under `sensors:`
  std::string kind;                          // sonar | vision | tabulated
  std::shared_ptr<const SensorModel> model;  // never null
  ForgettingFactor forgetting;               // forgetting of this sensor's information
};

struct EnvironmentModels {
  double prior_occupied = 0.5;                   // P(occupied) of a cell nobody has seen
  ForgettingFactor prior_forgetting;             // forgetting of the a-priori information
  float evidence_bound = kDefaultEvidenceBound;  // |ln Lambda(+)/Lambda(-)| <= bound
  double occupied_threshold = 0.64;              // belief above which a cell is declared occupied
  std::vector<SensorSettings> sensors;

  // Throws EnvironmentConfigError if no sensor has that name.
  const SensorSettings& sensor(const std::string& name) const;
};

// Throws EnvironmentConfigError naming the key and the problem (unreadable file, malformed YAML,
// wrong type, value out of range, invalid table).
EnvironmentModels loadEnvironmentModels(const std::string& path);
EnvironmentModels parseEnvironmentModels(const std::string& yaml_text);

#ifdef FUSION_CORE_ENVIRONMENT_CONFIG
// The version-controlled defaults (config/environment_models.yaml).
inline const char* defaultEnvironmentModelsPath() { return FUSION_CORE_ENVIRONMENT_CONFIG; }
#endif

}  // namespace fusion_core::environment
