#include "fusion_core/experiments/thesis_nodes.h"

#include "fusion_core/state/local_filter_node.h"

namespace fusion_core {
namespace state {

const char* thesisSensorName(int sensor) {
  switch (sensor) {
    case kCompassSensor:
      return "compass";
    case kBeaconSensor:
      return "beacon";
    case kOdometerSensor:
      return "odometer";
    default:
      return "unknown";
  }
}

int measurementDim(const StateFusionConfig& config, int sensor) {
  if (sensor == kCompassSensor) return 1;
  if (sensor == kBeaconSensor && config.beacon_model == BeaconModel::kRanges) return 4;
  return 3;
}

namespace {

const SensorConfig& sensorConfig(const StateFusionConfig& config, int sensor) {
  switch (sensor) {
    case kCompassSensor:
      return config.compass;
    case kBeaconSensor:
      return config.beacon;
    case kOdometerSensor:
      return config.odometer;
    default:
      throw ConfigError("unknown thesis sensor " + std::to_string(sensor));
  }
}

template <int M>
Eigen::Matrix<double, M, M> noiseMatrix(const std::vector<double>& variances) {
  Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Zero();
  for (int i = 0; i < M; ++i) R(i, i) = variances.at(i);
  return R;
}

template <typename Layout, typename Observation, int K>
std::unique_ptr<FusionNode<K>> node(
    const StateFusionConfig& config, int sensor, const Observation& observation,
    const Eigen::Matrix<double, Observation::M, Observation::M>& R) {
  constexpr int N = Layout::kDim;
  StateMatrix<N> W = processNoiseMatrix<Layout>(sensorConfig(config, sensor));
  if constexpr (N == SharedLayout::kDim) {
    if (config.shared_model_uses_central_noise) W = centralizedProcessNoise(config);
  }
  const ProcessModel<Layout> process(config.process, W);
  NodeOptions options = config.node;
  if (sensor == kCompassSensor && !config.compass_internal_validation) {
    options.internal_gate = ChiSquareGate(1.0);
  }
  return std::make_unique<LocalFilterNode<Layout, Observation, K>>(
      sensor, thesisSensorName(sensor), options, process, observation, R, StateVector<N>::Zero(),
      StateMatrix<N>::Identity() * config.initial_variance);
}

template <typename Layout, int K, typename CompassLayoutT, typename BeaconLayoutT,
          typename OdometerLayoutT>
std::unique_ptr<FusionNode<K>> makeNode(const StateFusionConfig& config, int sensor) {
  switch (sensor) {
    case kCompassSensor:
      return node<CompassLayoutT, CompassObservation<CompassLayoutT>, K>(
          config, sensor, {}, noiseMatrix<1>(config.compass.measurement_variance));
    case kBeaconSensor:
      if (config.beacon_model == BeaconModel::kRanges) {
        BeaconRangeObservation<BeaconLayoutT> ranges;
        ranges.geometry = config.beacon_geometry;
        return node<BeaconLayoutT, BeaconRangeObservation<BeaconLayoutT>, K>(
            config, sensor, ranges, Eigen::Matrix4d::Identity() * config.beacon_range_variance);
      }
      return node<BeaconLayoutT, PoseObservation<BeaconLayoutT>, K>(
          config, sensor, {}, noiseMatrix<3>(config.beacon.measurement_variance));
    case kOdometerSensor:
      return node<OdometerLayoutT, OdometerObservation<OdometerLayoutT>, K>(
          config, sensor, {}, noiseMatrix<3>(config.odometer.measurement_variance));
    default:
      throw ConfigError("unknown thesis sensor " + std::to_string(sensor));
  }
}

}  // namespace

std::unique_ptr<FusionNode<6>> makeSharedModelNode(const StateFusionConfig& config, int sensor) {
  return makeNode<SharedLayout, 6, SharedLayout, SharedLayout, SharedLayout>(config, sensor);
}

std::unique_ptr<FusionNode<3>> makePerSensorNode(const StateFusionConfig& config, int sensor) {
  return makeNode<CommonLayout, 3, CompassLayout, CommonLayout, OdometerLayout>(config, sensor);
}

template <>
NodeList<6> makeThesisNodes<6>(const StateFusionConfig& config) {
  NodeList<6> nodes;
  for (int s = 0; s < kThesisSensors; ++s) nodes.push_back(makeSharedModelNode(config, s));
  return nodes;
}

template <>
NodeList<3> makeThesisNodes<3>(const StateFusionConfig& config) {
  NodeList<3> nodes;
  for (int s = 0; s < kThesisSensors; ++s) nodes.push_back(makePerSensorNode(config, s));
  return nodes;
}

StateMatrix<6> centralizedProcessNoise(const StateFusionConfig& config) {
  switch (config.centralized_noise) {
    case CentralizedNoise::kBeacon:
      return processNoiseMatrix<SharedLayout>(config.beacon);
    case CentralizedNoise::kCompass:
      return processNoiseMatrix<SharedLayout>(config.compass);
    case CentralizedNoise::kOdometer:
      return processNoiseMatrix<SharedLayout>(config.odometer);
    case CentralizedNoise::kSum:
    default:
      return processNoiseMatrix<SharedLayout>(config.compass) +
             processNoiseMatrix<SharedLayout>(config.beacon) +
             processNoiseMatrix<SharedLayout>(config.odometer);
  }
}

ThesisCentralizedFilter::ThesisCentralizedFilter(const StateFusionConfig& config)
    : ThesisCentralizedFilter(config, centralizedProcessNoise(config)) {}

ThesisCentralizedFilter::ThesisCentralizedFilter(const StateFusionConfig& config,
                                                 const StateMatrix<6>& noise)
    : config_(config),
      ekf_(ProcessModel<SharedLayout>(config.process, noise), config.node.internal_gate) {
  reset(0.0);
}

void ThesisCentralizedFilter::reset(double stamp) {
  ekf_.reset(stamp, StateVector<6>::Zero(), StateMatrix<6>::Identity() * config_.initial_variance);
}

bool ThesisCentralizedFilter::addMeasurement(int sensor, const MeasurementVector& z) {
  bool ok = false;
  if (z.size() != measurementDim(config_, sensor) || !z.allFinite()) {
    ++rejected_;
    return false;
  }
  switch (sensor) {
    case kCompassSensor:
      ok = ekf_.addMeasurement(CompassObservation<SharedLayout>(),
                               noiseMatrix<1>(config_.compass.measurement_variance),
                               Measurement<1>(z(0)));
      break;
    case kBeaconSensor:
      if (config_.beacon_model == BeaconModel::kRanges) {
        BeaconRangeObservation<SharedLayout> ranges;
        ranges.geometry = config_.beacon_geometry;
        ok =
            ekf_.addMeasurement(ranges, Eigen::Matrix4d::Identity() * config_.beacon_range_variance,
                                Measurement<4>(z.head<4>()));
      } else {
        ok = ekf_.addMeasurement(PoseObservation<SharedLayout>(),
                                 noiseMatrix<3>(config_.beacon.measurement_variance),
                                 Measurement<3>(z.head<3>()));
      }
      break;
    case kOdometerSensor:
      ok = ekf_.addMeasurement(OdometerObservation<SharedLayout>(),
                               noiseMatrix<3>(config_.odometer.measurement_variance),
                               Measurement<3>(z.head<3>()));
      break;
    default:
      break;
  }
  if (!ok) ++rejected_;
  return ok;
}

}  // namespace state
}  // namespace fusion_core
