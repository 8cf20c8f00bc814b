#pragma once
// The simulated robot is built from robot_driver's RobotDescription (config/robot.yaml), the
// description the driver and the URDF use: no second parser. These free functions give the
// simulator what only it needs from it: the footprint's corners for collisions and the
// sensors' mounts as planar poses.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot_driver/config/robot_description.h"
#include "robot_sim/common/pose2.h"

namespace robot_sim {

using robot_driver::config::loadRobotDescription;
using robot_driver::config::parseRobotDescription;
using robot_driver::config::RobotDescription;

struct MountedSensor {
  std::string name;
  Pose2 pose;  // in base_link
  double z = 0.0;
};

struct TurretMount {
  std::string name;
  Pose2 pose;  // pose of the turret's zero direction in base_link
  double z = 0.0;
  std::vector<std::string> receiver_names;
  std::vector<double> receiver_offsets;  // m, lateral (turret y axis), left positive
};

// The footprint's corners (robot.yaml footprint, centred on base_link) at a pose.
std::vector<Eigen::Vector2d> footprintCorners(const RobotDescription& robot, const Pose2& pose);

MountedSensor compassMount(const RobotDescription& robot);
std::vector<MountedSensor> beltMounts(const RobotDescription& robot);
std::vector<MountedSensor> beaconReceiverMounts(const RobotDescription& robot);
TurretMount turretMount(const RobotDescription& robot, std::size_t index);

}  // namespace robot_sim
