#include "robot_sim/devices/sonar_turret.h"

#include <algorithm>

namespace robot_sim {

SonarTurret::SonarTurret(const RobotDescription& robot, std::size_t index,
                         const SonarParameters& sonar, const TurretParameters& mechanism,
                         uint64_t seed)
    : description_(turretMount(robot, index)),
      index_(static_cast<uint8_t>(index)),
      sonar_(sonar),
      mechanism_(degToRad(robot.turrets.step_deg), mechanism),
      random_(seed, "turret/" + description_.name),
      fault_random_(seed, "faults/turret/" + description_.name),
      names_{description_.name, "turrets", "sonar"},
      stuck_(description_.receiver_names.size()) {
  for (const auto& rx : description_.receiver_names) {
    std::vector<std::string> n{description_.name + "_" + rx};
    n.insert(n.end(), names_.begin(), names_.end());
    receiver_names_.push_back(n);
  }
}

Pose2 SonarTurret::emitterPose(const Pose2& robot_pose) const {
  return robot_pose.compose(description_.pose).compose({0.0, 0.0, mechanism_.trueAngle()});
}

Eigen::Vector2d SonarTurret::receiverPosition(std::size_t receiver, const Pose2& robot_pose) const {
  return emitterPose(robot_pose).transform({0.0, description_.receiver_offsets.at(receiver)});
}

std::optional<robot_driver::emulation::TurretReading> SonarTurret::fire(const DeviceContext& c) {
  const FaultEffect unit = c.effect(names_);
  const Pose2 emitter = emitterPose(c.drive.pose());
  const Echo echo = firePulse(c.world, emitter, sonar_, random_);
  robot_driver::emulation::TurretReading r;
  r.stamp = c.t;
  r.turret = index_;
  r.angle = mechanism_.angle();
  const std::size_t receivers = description_.receiver_names.size();
  r.echo.resize(receivers);
  r.ranges.resize(receivers);
  for (std::size_t i = 0; i < receivers; ++i) {
    const FaultEffect f = c.effect(receiver_names_[i]);  // includes the turret's own faults
    const Eigen::Vector2d rx = receiverPosition(i, c.drive.pose());
    // echo.point is the reflecting point on the surface: half the path emitter -> it -> rx.
    const double path =
        echo.found ? ((echo.point - emitter.position()).norm() + (echo.point - rx).norm()) / 2
                   : 0.0;
    SonarMeasurement m = measureSonar(echo, path, sonar_, random_);
    if (m.echo && !m.too_close) {
      m.range += f.bias;
      if (f.noise_stddev > 0) m.range += fault_random_.gaussian(f.noise_stddev);
    }
    const auto held = stuck_[i].apply(f.stuck, {m.range, m.echo});
    r.echo[i] = held.second && !f.silent;
    r.ranges[i] = r.echo[i] ? std::max(0.0, held.first) : 0.0;
  }
  if (unit.silent) return std::nullopt;
  return r;
}

}  // namespace robot_sim
