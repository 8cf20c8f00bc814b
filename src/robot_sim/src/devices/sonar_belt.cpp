#include "robot_sim/devices/sonar_belt.h"

#include <algorithm>
#include <cmath>

namespace robot_sim {

SonarBelt::SonarBelt(const RobotDescription& robot, const SonarParameters& parameters,
                     Pattern pattern, uint64_t seed)
    : transducers_(beltMounts(robot)),
      parameters_(parameters),
      robot_max_range_(parameters.max_range),
      pattern_(pattern),
      random_(seed, "sonar_belt"),
      fault_random_(seed, "faults/sonar_belt"),
      stuck_(transducers_.size()) {
  for (const auto& t : transducers_) names_.push_back({"sonar_" + t.name, "sonar_belt", "sonar"});
}

void SonarBelt::setMode(Pattern pattern, double max_range) {
  if (!std::isfinite(max_range)) max_range = parameters_.max_range;
  pending_mode_ = std::make_pair(
      pattern, std::clamp(max_range, parameters_.min_range + 0.01, robot_max_range_));
}

std::vector<uint8_t> SonarBelt::nextCycle() {
  if (pending_mode_) {
    pattern_ = pending_mode_->first;
    parameters_.max_range = pending_mode_->second;
    pending_mode_.reset();
  }
  std::vector<uint8_t> fire;
  for (std::size_t i = 0; i < transducers_.size(); ++i) {
    bool on = true;
    switch (pattern_) {
      case Pattern::kCircular:
        break;
      case Pattern::kFrontOnly:
        on = std::abs(wrapAngle(transducers_[i].pose.yaw)) <= degToRad(45.0) + 1e-9;
        break;
      case Pattern::kAlternating:
        on = (i % 2) == (cycle_ % 2);
        break;
    }
    if (on) fire.push_back(static_cast<uint8_t>(i));
  }
  ++cycle_;
  return fire;
}

Pose2 SonarBelt::transducerPose(uint8_t transducer, const Pose2& robot_pose) const {
  return robot_pose.compose(transducers_[transducer].pose);
}

std::optional<robot_driver::emulation::SonarReading> SonarBelt::fire(uint8_t transducer,
                                                                     const DeviceContext& c) {
  if (transducer >= transducers_.size()) return std::nullopt;
  const FaultEffect f = c.effect(names_[transducer]);
  const Echo echo =
      firePulse(c.world, transducerPose(transducer, c.drive.pose()), parameters_, random_);
  SonarMeasurement m = measureSonar(echo, echo.range, parameters_, random_);
  if (m.echo && !m.too_close) {  // a too-close reading carries no range to bias
    m.range += f.bias;
    if (f.noise_stddev > 0) m.range += fault_random_.gaussian(f.noise_stddev);
  }
  const auto held = stuck_[transducer].apply(f.stuck, {m.range, m.echo});
  if (f.silent) return std::nullopt;
  robot_driver::emulation::SonarReading r;
  r.stamp = c.t;
  r.transducer = transducer;
  // Too close goes out as an echo at range 0 (board protocol), which the driver publishes
  // as -Inf (REP-117); a biased range below the dead zone reads the same.
  r.echo = held.second;
  r.range = held.second ? std::max(0.0, held.first) : 0.0;
  return r;
}

}  // namespace robot_sim
