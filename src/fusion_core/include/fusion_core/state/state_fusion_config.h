#pragma once
// Parameters of the state fusion (thesis chapter 3, appendix D), read from
// config/state_fusion.yaml. Defaults are the thesis's values; every value the thesis leaves
// open is documented next to its key in that file.

#include "fusion_core/state/external_validation.h"
#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/local_enu_frame.h"
#include "fusion_core/state/measurement_noise.h"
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

// The state layout of a general robot's nodes (`robot.state_layout`): the unicycle (x, y,
// theta) with the odometry twist or the demanded velocity as its control input, or the
// velocity layout (x, y, theta, v, omega) for robots whose odometry gives a twist.
enum class StateLayoutChoice { kUnicycle, kVelocity };

// Measurement models: the general robot's (`robot.measurements.<name>`) and the thesis's
// lagged compass, biased odometer and beacon ranges.
enum class MeasurementKind {
  kPlanarPose,
  kYaw,
  kYawRate,
  kBodyVelocity,
  kGnssPosition,
  kCompass,
  kOdometer,
  kBeaconRanges
};
const char* measurementKindName(MeasurementKind kind);  // the YAML key

// One measurement model's noise: the fixed R (diagonal variances, one per component of the
// full model: pose x, y, yaw; velocity v, omega; GNSS east, north) and how a reading's own
// covariance is used.
struct MeasurementNoiseConfig {
  std::vector<double> variance;
  CovarianceSource source = CovarianceSource::kReading;
  std::vector<double> override_variance;  // empty or one per component; NaN (.nan) = keep
  std::vector<double> floor_variance;     // empty or one per component
};

struct RobotFilterConfig {
  StateLayoutChoice layout = StateLayoutChoice::kUnicycle;
  // noise_scaling is `integrated` by default: the covariance does not depend on the call rate.
  ProcessModelParameters process{
      4.0, CompassDiscretisation::kExact, BiasModel::kRandomWalk, NoiseScaling::kIntegrated, 0.0,
      0.0};
  std::map<std::string, double> process_noise_density;  // state -> W (unit^2 / s)
  std::map<std::string, double> initial_variance;       // state -> P(0) (unit^2)
  std::map<MeasurementKind, MeasurementNoiseConfig> measurements;
  // GNSS datum: from the first valid fix (true) or `gnss_datum`.
  bool gnss_datum_from_first_fix = true;
  GeodeticPoint gnss_datum;
};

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
  // Robots other than the thesis's (section `robot`).
  RobotFilterConfig robot;

  // The thesis's appendix D values (the defaults of config/state_fusion.yaml).
  static StateFusionConfig thesisDefaults();
};

// Reads a YAML file; throws ConfigError naming the offending key for a wrong value.
StateFusionConfig loadStateFusionConfig(const std::string& path);
// The same from YAML text (tests).
StateFusionConfig parseStateFusionConfig(const std::string& yaml_text);

// A diagonal N x N matrix from a map state name -> value over the states of the layout
// (states the layout does not have are ignored; missing ones get `fallback`).
template <typename Layout>
StateMatrix<Layout::kDim> diagonalFromNames(const std::map<std::string, double>& values,
                                            double fallback) {
  StateMatrix<Layout::kDim> D = StateMatrix<Layout::kDim>::Zero();
  const auto names = stateNames<Layout>();
  for (int i = 0; i < Layout::kDim; ++i) {
    const auto it = values.find(names[i]);
    D(i, i) = it == values.end() ? fallback : it->second;
  }
  return D;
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
