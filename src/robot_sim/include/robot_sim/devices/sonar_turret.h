#pragma once
// A rotating turret: one emitter and its receivers side by side (three on the thesis's
// triaural turrets; as many as robot.yaml lists), turned by a stepper. Each firing traces the
// emitter's beam; every receiver reports half the length of the path emitter -> reflecting point ->
// receiver, so the three ranges differ by the target's bearing (which is what triaural perception
// exploits), each with its own noise. Fault names: the turret's name (turret_front), "turrets",
// "sonar", and per receiver <turret>_<receiver> (turret_front_rx_left); bias and noise in metres.

#include <optional>
#include <vector>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/device_context.h"
#include "robot_sim/sensors/sonar_model.h"
#include "robot_sim/sensors/turret_mechanism.h"

namespace robot_sim {

class SonarTurret {
 public:
  SonarTurret(const RobotDescription& robot, std::size_t index, const SonarParameters& sonar,
              const TurretParameters& mechanism, uint64_t seed);

  void pointTo(double angle) { mechanism_.pointTo(angle); }
  void reset() { mechanism_.reset(); }
  void advance(double dt) { mechanism_.advance(dt, random_); }
  const TurretMechanism& mechanism() const { return mechanism_; }

  std::optional<robot_driver::emulation::TurretReading> fire(const DeviceContext& context);
  // Pose of the emitter's beam in the map for a robot pose (the turret's real angle).
  Pose2 emitterPose(const Pose2& robot_pose) const;
  Eigen::Vector2d receiverPosition(std::size_t receiver, const Pose2& robot_pose) const;
  const std::string& name() const { return description_.name; }

 private:
  TurretMount description_;
  uint8_t index_;
  SonarParameters sonar_;
  TurretMechanism mechanism_;
  RandomStream random_;
  RandomStream fault_random_;
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> receiver_names_;
  std::vector<StuckValue<std::pair<double, bool>>> stuck_;  // per receiver
};

}  // namespace robot_sim
