#pragma once
// Parameters of the state fusion (thesis chapter 3, appendix D), read from
// config/state_fusion.yaml. Defaults are the thesis's values; every value the thesis leaves
// open is documented next to its key in that file.

#include "fusion_core/state/external_validation.h"
#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/process_model.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fusion_core {
namespace state {

enum class ModelVariant { kShared, kPerSensor };  // appendix D variant A / variant B
enum class SelectionRule { kMinDeterminant, kBhattacharyya };
enum class BeaconModel { kPose, kRanges };
enum class CentralizedNoise { kSum, kBeacon, kCompass, kOdometer };

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SensorConfig {
  std::vector<double> measurement_variance;     // diagonal of R
  std::map<std::string, double> process_noise;  // state name -> Q entry (G = dt I_sel)
};

struct StateFusionConfig {
  ModelVariant variant = ModelVariant::kShared;
  ProcessModelParameters process;
  double initial_variance = 1000.0;  // P(0|0) = 1000 I (D.24)
  NodeOptions node;
  double internal_confidence = 0.99;
  double external_confidence = 0.99;
  double listen_window = 0.05;  // s, Delta t_i
  SelectionRule selection = SelectionRule::kMinDeterminant;
  double selection_max_age = 1.0;
  CentralizedNoise centralized_noise = CentralizedNoise::kSum;
  // Variant A: every node uses the centralized filter's process noise (true, the reading
  // under which the thesis's "equal to the centralized filter" holds) or its own sensor's
  // (false, appendix D as listed).
  bool shared_model_uses_central_noise = false;
  // false: the compass node accepts its own readings unvalidated (fault-injection runs only).
  bool compass_internal_validation = true;
  SensorConfig compass;
  SensorConfig beacon;
  SensorConfig odometer;
  BeaconModel beacon_model = BeaconModel::kPose;
  double beacon_range_variance = 0.0004;  // m^2 per range, ranges model only
  BeaconGeometry beacon_geometry;

  // The thesis's appendix D values (the defaults of config/state_fusion.yaml).
  static StateFusionConfig thesisDefaults();
};

// Reads a YAML file; throws ConfigError naming the offending key for a wrong value.
StateFusionConfig loadStateFusionConfig(const std::string& path);
// The same from YAML text (tests).
StateFusionConfig parseStateFusionConfig(const std::string& yaml_text);

// Names of the states of a layout, in order ("x", "y", "theta", "theta_c", "x_e", "y_e").
template <typename Layout>
std::vector<std::string> stateNames() {
  std::vector<std::string> names{"x", "y", "theta"};
  names.resize(Layout::kDim);
  if (Layout::kCompassLag >= 0) names[Layout::kCompassLag] = "theta_c";
  if (Layout::kBiasX >= 0) names[Layout::kBiasX] = "x_e";
  if (Layout::kBiasY >= 0) names[Layout::kBiasY] = "y_e";
  return names;
}

// W = G Q G^T / dt^2 of a sensor's node, over the states of the layout; states of the
// sensor's config that the layout does not have are ignored.
template <typename Layout>
StateMatrix<Layout::kDim> processNoiseMatrix(const SensorConfig& sensor) {
  StateMatrix<Layout::kDim> W = StateMatrix<Layout::kDim>::Zero();
  const auto names = stateNames<Layout>();
  for (const auto& entry : sensor.process_noise) {
    for (int i = 0; i < Layout::kDim; ++i) {
      if (names[i] == entry.first) W(i, i) = entry.second;
    }
  }
  return W;
}

}  // namespace state
}  // namespace fusion_core
