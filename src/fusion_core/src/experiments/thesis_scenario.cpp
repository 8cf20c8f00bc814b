#include "fusion_core/experiments/thesis_scenario.h"

#include "fusion_core/experiments/thesis_nodes.h"
#include "fusion_core/state/observation_models.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace fusion_core {
namespace state {

namespace {
// Speed plan (Fig. 3-6; lengths OPEN): accelerate to 0.5 m/s, 15 s straight, speed up to
// 1 m/s, 8 s straight, a 180-degree left turn at 1 m/s (radius 2 m), straight back at 1 m/s,
// slow down to 0.5 m/s until the end (about 42 m in 60 s).
constexpr double kTurnStart = 27.0;
constexpr double kTurnEnd = 33.3;                         // on the control grid
const double kTurnRate = M_PI / (kTurnEnd - kTurnStart);  // ~0.499 rad/s: radius ~2 m

double ramp(double t, double t0, double t1, double v0, double v1) {
  if (t <= t0) return v0;
  if (t >= t1) return v1;
  return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
}
}  // namespace

Control ThesisScenario::plannedControl(double t) const {
  Control u;
  if (t < 2.0) {
    u.speed = ramp(t, 0.0, 2.0, 0.1, 0.5);
  } else if (t < 17.0) {
    u.speed = 0.5;
  } else if (t < 19.0) {
    u.speed = ramp(t, 17.0, 19.0, 0.5, 1.0);
  } else if (t < 45.0) {
    u.speed = 1.0;
  } else {
    u.speed = ramp(t, 45.0, 47.0, 1.0, 0.5);
  }
  u.turn_rate = (t >= kTurnStart && t < kTurnEnd) ? kTurnRate : 0.0;
  return u;
}

ThesisScenario::ThesisScenario(const ScenarioConfig& config) : config_(config) {
  std::mt19937 rng(config.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double end = endTime() + 1.0;

  // Demanded controls at the control period.
  const int control_steps = static_cast<int>(std::ceil(end / config.control_period));
  for (int i = 0; i < control_steps; ++i) {
    const double t = i * config.control_period;
    controls_.emplace_back(t, plannedControl(t + 1e-9));
  }

  // Truth on a fine grid: the model (3.80) with the demanded controls; theta_c by the exact
  // first-order lag; odometers by dead reckoning with noisy per-control-step increments.
  Sample s;
  s.pose = PlanarPose{0.0, 0.0, 0.0};
  s.lag = 0.0;
  s.odometer = s.pose;
  samples_.push_back(s);
  std::size_t next_control = 0;
  Control u;
  double odo_scale = 1.0, odo_turn = 0.0;
  const int steps = static_cast<int>(std::ceil(end / kStep));
  for (int i = 0; i < steps; ++i) {
    const double t = i * kStep;
    while (next_control < controls_.size() && controls_[next_control].first <= t + 1e-12) {
      u = controls_[next_control].second;
      // New odometer error for this control step (wheel slip, quantisation).
      odo_scale = 1.0 + config.odometer_distance_sigma * normal(rng);
      const double steps_per_control = config.control_period / kStep;
      odo_turn = config.odometer_turn_sigma * normal(rng) / steps_per_control;
      ++next_control;
    }
    s.pose = stepUnicycle(s.pose, u, kStep);
    const double a = 1.0 - std::exp(-kStep / config.compass_time_constant);
    s.lag = wrapAngle(s.lag + a * wrapAngle(s.pose.theta - s.lag));
    Control odo_u{u.speed * odo_scale, u.turn_rate};
    s.odometer = stepUnicycle(s.odometer, odo_u, kStep);
    s.odometer.theta = wrapAngle(s.odometer.theta + odo_turn);
    samples_.push_back(s);
  }

  // Readings, slot by slot.
  BeaconRangeObservation<CommonLayout> ranges;
  ranges.geometry = config.beacon_geometry;
  for (int sensor = 0; sensor < kThesisSensors; ++sensor) {
    readings_[sensor].resize(config.slots);
    for (int k = 0; k < config.slots; ++k) {
      ScenarioReading& r = readings_[sensor][k];
      r.request = slotTime(k) + config.sampling_jitter * uniform(rng);
      r.stamp = r.request - config.reading_latency * uniform(rng);
      r.present = true;
      const PlanarPose p = truth(r.stamp);
      if (sensor == kCompassSensor) {
        r.z.resize(1);
        double z = trueCompassLag(r.stamp) + config.compass_sigma * normal(rng);
        if (r.stamp >= config.compass_bias_start) z += config.compass_bias;
        r.z(0) = wrapAngle(z);
      } else if (sensor == kBeaconSensor) {
        if (config.beacon_outage_start >= 0 && k >= config.beacon_outage_start &&
            k < config.beacon_outage_start + config.beacon_outage_slots) {
          r.present = false;
          continue;
        }
        if (config.beacon_model == BeaconModel::kRanges) {
          Measurement<4> h;
          Jacobian<4, 3> H;
          ranges.evaluate(StateVector<3>(p.x, p.y, p.theta), h, H);
          r.z = h;
          for (int i = 0; i < 4; ++i) r.z(i) += config.beacon_range_sigma * normal(rng);
        } else {
          r.z.resize(3);
          r.z << p.x + config.beacon_sigma_xy * normal(rng),
              p.y + config.beacon_sigma_xy * normal(rng),
              wrapAngle(p.theta + config.beacon_sigma_theta * normal(rng));
        }
      } else {
        const PlanarPose o = odometerPose(r.stamp);
        r.z.resize(3);
        r.z << o.x, o.y, o.theta;
      }
    }
  }
}

const ThesisScenario::Sample& ThesisScenario::sampleBefore(double t) const {
  const double index = std::floor(std::max(t, 0.0) / kStep);
  const std::size_t i = std::min(static_cast<std::size_t>(index), samples_.size() - 1);
  return samples_[i];
}

PlanarPose ThesisScenario::truth(double t) const {
  const Sample& s = sampleBefore(t);
  const double t0 = std::floor(std::max(t, 0.0) / kStep) * kStep;
  // The control active at t0.
  Control u;
  for (const auto& c : controls_) {
    if (c.first > t0 + 1e-12) break;
    u = c.second;
  }
  return stepUnicycle(s.pose, u, std::max(0.0, t - t0));
}

double ThesisScenario::trueCompassLag(double t) const { return sampleBefore(t).lag; }

PlanarPose ThesisScenario::odometerPose(double t) const { return sampleBefore(t).odometer; }

}  // namespace state
}  // namespace fusion_core
