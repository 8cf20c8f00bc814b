#pragma once
// The parts of robot_driver/config/robot.yaml the simulator needs: footprint, wheels,
// encoders, the sensors' placement and rates. The same file configures the driver.

#include <string>
#include <vector>

#include "robot_sim/common/pose2.h"

namespace robot_sim {

struct MountedSensor {
  std::string name;
  Pose2 pose;  // in base_link
  double z = 0.0;
};

struct TurretDescription {
  std::string name;
  Pose2 pose;  // pose of the turret's zero direction in base_link
  double z = 0.0;
  std::vector<std::string> receiver_names;
  std::vector<double> receiver_offsets;  // m, lateral (turret y axis), left positive
};

struct RobotDescription {
  double length = 0.65, width = 0.65, height = 1.75;
  double wheel_radius = 0.10;
  double track = 0.50;
  double max_speed = 1.0;  // m/s at the wheel rim

  int counts_per_revolution = 2000;
  double gear_ratio = 1.0;
  int counter_bits = 16;
  double encoder_rate = 20.0;
  int left_direction = 1, right_direction = 1;
  double dynamo_rate = 20.0;

  MountedSensor compass;
  double compass_rate = 1.0;
  double compass_time_constant = 4.0;

  std::vector<MountedSensor> belt;
  double belt_min_range = 0.30, belt_max_range = 5.0, belt_field_of_view = 0.4363;
  double belt_rate = 1.0;

  std::vector<TurretDescription> turrets;
  double turret_step = 0.05235987755982989;  // rad (3 degrees)
  double turret_min_range = 0.30, turret_max_range = 5.0, turret_field_of_view = 0.4363;
  double turret_rate = 1.6667;

  std::vector<MountedSensor> beacon_receivers;
  double beacon_rate = 0.6667;
  double beacon_range_stddev = 0.02;

  // The footprint's corners at a pose.
  std::vector<Eigen::Vector2d> footprint(const Pose2& pose) const;
};

// Reads robot.yaml. Throws std::runtime_error naming the file and key for any bad value.
RobotDescription loadRobotDescription(const std::string& path);

}  // namespace robot_sim
