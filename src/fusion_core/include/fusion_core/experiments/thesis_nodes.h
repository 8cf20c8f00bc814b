#pragma once
// The thesis's three logical position sensors as fusion nodes (3.5.1, appendix D), built from
// a StateFusionConfig: S1 compass, S2 beacons, S3 odometers (the numbering of the results,
// digest 11.1), in either model variant, and the centralized reference filter over them.

#include "fusion_core/state/centralized_ekf.h"
#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/state_fusion_config.h"

#include <memory>
#include <vector>

namespace fusion_core {
namespace state {

enum ThesisSensor : int { kCompassSensor = 0, kBeaconSensor = 1, kOdometerSensor = 2 };
constexpr int kThesisSensors = 3;
const char* thesisSensorName(int sensor);  // "compass", "beacon", "odometer"
int measurementDim(const StateFusionConfig& config, int sensor);

template <int K>
using NodeList = std::vector<std::unique_ptr<FusionNode<K>>>;

// One node of the thesis's sensor `sensor`, exchanging K = 6 (shared, variant A) or K = 3
// (per sensor, variant B) states; ids are the sensor numbers.
std::unique_ptr<FusionNode<6>> makeSharedModelNode(const StateFusionConfig& config, int sensor);
std::unique_ptr<FusionNode<3>> makePerSensorNode(const StateFusionConfig& config, int sensor);

template <int K>
NodeList<K> makeThesisNodes(const StateFusionConfig& config);

// The centralized EKF over the shared 6-state layout with every sensor's observation model.
class ThesisCentralizedFilter {
 public:
  // noise: the centralized process noise (config.centralized_noise unless overridden).
  explicit ThesisCentralizedFilter(const StateFusionConfig& config);
  ThesisCentralizedFilter(const StateFusionConfig& config, const StateMatrix<6>& noise);

  void reset(double stamp);
  bool addControl(double stamp, const Control& u) { return ekf_.addControl(stamp, u); }
  void beginGroup(double stamp) { ekf_.beginGroup(stamp); }
  // Gated measurement of sensor `sensor`; returns whether it was accepted.
  bool addMeasurement(int sensor, const MeasurementVector& z);
  void commitGroup() { ekf_.commitGroup(); }
  void advanceTo(double t) { ekf_.advanceTo(t); }
  void predicted(double t, StateVector<6>& x, StateMatrix<6>& P) const { ekf_.predicted(t, x, P); }
  const StateVector<6>& mean() const { return ekf_.mean(); }
  const StateMatrix<6>& covariance() const { return ekf_.covariance(); }
  double lastUpdate() const { return ekf_.lastUpdate(); }
  std::uint32_t rejected() const { return rejected_; }

 private:
  StateFusionConfig config_;
  CentralizedEkf<SharedLayout> ekf_;
  std::uint32_t rejected_ = 0;
};

// The centralized process noise of config.centralized_noise (a 6 x 6 W).
StateMatrix<6> centralizedProcessNoise(const StateFusionConfig& config);

}  // namespace state
}  // namespace fusion_core
