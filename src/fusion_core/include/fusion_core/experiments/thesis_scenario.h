#pragma once
// The simulated world of the thesis's experiments (3.5): the trajectory of Fig. 3-6 (speeds
// 0.5-1 m/s, straight segments, one 180-degree turn made at 1 m/s), generated noise-free from
// the vehicle model with the demanded controls, and the readings of the three sensors (Fig.
// 3-7): a compass with a first-order lag, beacons, and odometers whose error grows with time.
// Everything the thesis leaves open (digest 16) is a field here, documented, with the value
// used in docs/state_fusion.md. Deterministic for a given seed.

#include "fusion_core/state/state_fusion_config.h"
#include "fusion_core/state/vehicle_model.h"

#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace fusion_core {
namespace state {

struct ScenarioConfig {
  std::uint32_t seed = 1998;
  int slots = 599;                 // measurements per sensor (L1898)
  double first_slot = 0.1;         // s, time of slot 0
  double sample_period = 0.1;      // s, every sensor (Ch. 5: the same rate); OPEN
  double control_period = 0.05;    // s, shorter than the sample period (Fig. 3-4); OPEN
  double sampling_jitter = 0.004;  // s, each request is U(0, jitter) after its slot time
  double reading_latency = 0.004;  // s, a physical reading is U(0, latency) older than its request
  double delay_min = 0.002;        // s, communication delay = min + Exp(mean); OPEN
  double delay_mean = 0.015;
  // Truth-side sensor errors (they differ from the filter's R, digest 16).
  double compass_sigma = 1.5 * M_PI / 180.0;  // rad, "one or two degrees"
  double compass_time_constant = 4.0;         // s, tau
  double beacon_sigma_xy = 0.1;               // m
  double beacon_sigma_theta = 0.1;            // rad, "very noisy" heading
  double beacon_range_sigma = 0.02;           // m, ranges model
  double odometer_distance_sigma = 0.02;      // fraction of each control step's distance
  double odometer_turn_sigma = 0.002;         // rad per control step
  // Faults.
  int beacon_outage_start = -1;  // first slot without beacon readings (-1: none)
  int beacon_outage_slots = 79;
  int beacon_receive_outage_start = -1;  // first slot the beacon node receives nothing
  int beacon_receive_outage_slots = 79;
  double compass_bias = 0.0;  // rad added to the compass readings from compass_bias_start on
  double compass_bias_start = std::numeric_limits<double>::infinity();
  // Beacon measurement model and geometry (from the filter's config).
  BeaconModel beacon_model = BeaconModel::kPose;
  BeaconGeometry beacon_geometry;
};

struct ScenarioReading {
  bool present = false;
  double request = 0.0;  // logical sensor's request time
  double stamp = 0.0;    // physical observation time
  MeasurementVector z;
};

class ThesisScenario {
 public:
  explicit ThesisScenario(const ScenarioConfig& config);

  const ScenarioConfig& config() const { return config_; }
  // Demanded controls, each from its stamp on.
  const std::vector<std::pair<double, Control>>& controls() const { return controls_; }
  // Readings of sensor s (ThesisSensor) in slot k.
  const ScenarioReading& reading(int sensor, int slot) const { return readings_[sensor][slot]; }
  double slotTime(int slot) const { return config_.first_slot + slot * config_.sample_period; }
  double endTime() const { return slotTime(config_.slots); }

  // True pose at t (the model integrated with the demanded controls).
  PlanarPose truth(double t) const;
  // True compass lag state theta_c at t.
  double trueCompassLag(double t) const;
  // The odometers' dead-reckoned pose at t (what they report, without the read noise).
  PlanarPose odometerPose(double t) const;

 private:
  static constexpr double kStep = 0.005;  // s, truth integration grid
  struct Sample {
    PlanarPose pose;
    double lag;
    PlanarPose odometer;
  };
  const Sample& sampleBefore(double t) const;
  Control plannedControl(double t) const;

  ScenarioConfig config_;
  std::vector<std::pair<double, Control>> controls_;
  std::vector<Sample> samples_;
  std::array<std::vector<ScenarioReading>, 3> readings_;
};

}  // namespace state
}  // namespace fusion_core
