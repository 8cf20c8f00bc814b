#include "robot_sim/robot/robot_layout.h"

namespace robot_sim {

std::vector<Eigen::Vector2d> footprintCorners(const RobotDescription& robot, const Pose2& pose) {
  const double hl = robot.footprint.length / 2, hw = robot.footprint.width / 2;
  return {pose.transform({hl, hw}), pose.transform({-hl, hw}), pose.transform({-hl, -hw}),
          pose.transform({hl, -hw})};
}

MountedSensor compassMount(const RobotDescription& robot) {
  const auto& c = robot.compass;
  return {c.frame, {c.x, c.y, c.yaw}, c.z};
}

std::vector<MountedSensor> beltMounts(const RobotDescription& robot) {
  std::vector<MountedSensor> mounts;
  for (const auto& t : robot.sonar_belt.transducers)
    mounts.push_back({t.name, {t.x, t.y, t.yaw}, robot.sonar_belt.z});
  return mounts;
}

std::vector<MountedSensor> beaconReceiverMounts(const RobotDescription& robot) {
  std::vector<MountedSensor> mounts;
  for (const auto& u : robot.beacon_receivers.units)
    mounts.push_back({u.name, {u.x, u.y, 0.0}, u.z});
  return mounts;
}

TurretMount turretMount(const RobotDescription& robot, std::size_t index) {
  const auto& u = robot.turrets.units.at(index);
  TurretMount t;
  t.name = u.name;
  t.pose = {u.x, u.y, u.zero_yaw};
  t.z = u.z;
  for (const auto& rx : u.receivers) {
    t.receiver_names.push_back(rx.name);
    t.receiver_offsets.push_back(rx.offset);
  }
  return t;
}

}  // namespace robot_sim
