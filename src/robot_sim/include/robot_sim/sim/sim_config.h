#pragma once
// The simulator's own parameters (config/sim.yaml): truth-side noise, timing, faults' link
// names, cameras, the route follower. The robot's geometry, sensor placement and rates come
// from robot.yaml (RobotDescription); this file only adds what a simulator needs.

#include <cstdint>
#include <string>
#include <vector>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/wheel_board.h"
#include "robot_sim/grid/surface_map.h"
#include "robot_sim/robot/diff_drive.h"
#include "robot_sim/robot/robot_layout.h"
#include "robot_sim/robot/route_follower.h"
#include "robot_sim/sensors/beacon_model.h"
#include "robot_sim/sensors/camera_model.h"
#include "robot_sim/sensors/compass_model.h"
#include "robot_sim/sensors/gnss_model.h"
#include "robot_sim/sensors/imu_model.h"
#include "robot_sim/sensors/sonar_model.h"
#include "robot_sim/sensors/turret_mechanism.h"

namespace robot_sim {

struct SimConfig {
  uint64_t seed = 1;
  double physics_step = 0.01;  // s
  double truth_rate = 50.0;    // Hz

  MotionParameters motion;
  double command_timeout = 1.0;  // s

  WheelBoardParameters wheel_board;
  double wheel_phase = 0.025;  // every phase > 0: no reading is stamped at time 0

  CompassParameters compass;  // time_constant from robot.yaml
  double compass_phase = 0.13;

  BeaconParameters beacons;  // range_stddev from robot.yaml
  double beacon_phase = 0.37;

  SonarParameters belt;    // cone, ranges from robot.yaml
  SonarParameters turret;  // cone, ranges from robot.yaml
  robot_driver::emulation::SonarPattern pattern = robot_driver::emulation::SonarPattern::kCircular;
  double belt_phase = 0.05;
  SurfaceParameters surfaces;

  TurretParameters turret_mechanism;
  // s, per turret; turrets beyond the list fire at first_turret_phase + i period / n.
  std::vector<double> turret_phases;
  double first_turret_phase = 0.05;

  std::vector<CameraParameters> cameras;
  double camera_phase = 0.21;

  // A generic robot's sensors, not the thesis's (off unless sim.yaml enables them).
  ImuParameters imu;
  GnssParameters gnss;

  bool route_enabled = true;
  RouteFollowerParameters route;

  std::vector<std::string> links{"odometry",   "compass", "beacons", "dynamos",
                                 "sonar_belt", "turrets", "vision"};
};

// Defaults from the robot description alone (no sim.yaml).
SimConfig defaultSimConfig(const RobotDescription& robot);
// The deviation_table of a compass calibration file in the driver's format.
robot_driver::compass::DeviationTable loadDeviationTable(const std::string& path);
// Reads sim.yaml on top of the robot's defaults. Throws std::runtime_error naming the key.
SimConfig loadSimConfig(const std::string& path, const RobotDescription& robot);

}  // namespace robot_sim
