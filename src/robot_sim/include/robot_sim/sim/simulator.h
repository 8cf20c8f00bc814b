#pragma once
// The simulator: the world, the robot and its devices, advanced in simulated time by a
// discrete-event loop. Motion and the compass lag are integrated exactly between events;
// motor response and noise update every physics step; every device measures at its own
// period and instant. Readings go to a ReadingSink (the board emulators, or the direct-mode
// publisher); board commands come back through the BoardCommandListener interface. Nothing
// here reads a wall clock: for a given seed (and commands) a run is identical at any
// real-time factor.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/beacon_board.h"
#include "robot_sim/devices/camera_device.h"
#include "robot_sim/devices/compass_device.h"
#include "robot_sim/devices/sonar_belt.h"
#include "robot_sim/devices/sonar_turret.h"
#include "robot_sim/devices/wheel_board.h"
#include "robot_sim/faults/fault_schedule.h"
#include "robot_sim/robot/diff_drive.h"
#include "robot_sim/robot/route_follower.h"
#include "robot_sim/sim/event_queue.h"
#include "robot_sim/sim/sim_config.h"
#include "robot_sim/world/world.h"
#include "robot_sim/world/world_description.h"

namespace robot_sim {

struct TruthSample {
  double stamp = 0.0;
  Pose2 pose;
  double linear = 0.0, angular = 0.0;  // body velocity over the ground
  double left_rim = 0.0, right_rim = 0.0;
  std::vector<Pose2> obstacles;
  uint64_t collisions = 0;
  bool blocked = false;
};

struct FaultState {
  double stamp = 0.0;
  std::vector<Fault> active;
  std::vector<LinkState> links;
};

// What the simulator offers beyond the device readings.
class SimObserver {
 public:
  virtual ~SimObserver() = default;
  virtual void onTruth(const TruthSample&) {}
  virtual void onCamera(const CameraFrame&) {}
  // The generic robot's sensors (sim.yaml imu, gnss): not the thesis's boards, so not readings
  // the driver's emulators take; published by the node in both modes.
  virtual void onImu(const ImuReading&) {}
  virtual void onGnss(const GnssReading&) {}
  virtual void onFaults(const FaultState&) {}
};

class Simulator : public robot_driver::emulation::BoardCommandListener {
 public:
  enum class CommandSource { kBoard, kVelocity };

  // Throws std::invalid_argument when the fault schedule names an unknown sensor or link.
  Simulator(RobotDescription robot, SimConfig config, WorldDescription world,
            FaultSchedule faults = {});

  void setReadingSink(robot_driver::emulation::ReadingSink* sink) { sink_ = sink; }
  void setObserver(SimObserver* observer);

  // Runs every event up to and including time t, then integrates the motion to t.
  void advanceTo(double t);
  double time() const { return t_; }

  // BoardCommandListener: what the driver asks of the boards.
  void onWheelSpeeds(double left, double right) override;
  void onSonarMode(robot_driver::emulation::SonarPattern pattern, double max_range) override;
  void onTurretReset(uint8_t turret) override;
  void onTurretPointTo(uint8_t turret, double angle) override;
  // cmd_vel: forward speed (m/s) and yaw rate (rad/s). False (and counted) when rejected.
  bool commandVelocity(double linear, double angular);

  bool routeActive() const { return route_ && !route_->finished(); }
  const RouteFollower* route() const { return route_ ? &*route_ : nullptr; }

  const RobotDescription& robot() const { return robot_; }
  const SimConfig& config() const { return config_; }
  const WorldDescription& description() const { return description_; }
  const World& world() const { return world_; }
  const DiffDrive& drive() const { return drive_; }
  const CompassDevice& compass() const { return compass_; }
  const SonarBelt& belt() const { return belt_; }
  const std::vector<SonarTurret>& turrets() const { return turrets_; }
  const BeaconBoard& beacons() const { return beacons_; }
  const ImuModel* imu() const { return imu_ ? &*imu_ : nullptr; }      // null: not enabled
  const GnssModel* gnss() const { return gnss_ ? &*gnss_ : nullptr; }  // null: not enabled
  const FaultSchedule& faults() const { return faults_; }
  FaultState faultState() const;
  TruthSample truth() const;

  // Every name a fault may target, and the logical-sensor links.
  std::set<std::string> sensorNames() const;
  // Readings produced per device ("wheels", "compass", "sonar_belt", "turret_front", ...).
  const std::map<std::string, uint64_t>& readingCounts() const { return counts_; }
  uint64_t rejectedCommands() const { return rejected_commands_; }
  uint64_t ignoredCommands() const { return ignored_commands_; }

 private:
  void schedule();
  void integrate(double dt);
  void physicsTick(double t);
  void fireBeltCycle(double t);
  void command(double left, double right);
  DeviceContext context(double t) const { return {t, world_, drive_, faults_}; }

  RobotDescription robot_;
  SimConfig config_;
  WorldDescription description_;
  FaultSchedule faults_;
  World world_;
  DiffDrive drive_;
  WheelBoard wheel_board_;
  CompassDevice compass_;
  BeaconBoard beacons_;
  SonarBelt belt_;
  std::vector<SonarTurret> turrets_;
  std::vector<CameraDevice> cameras_;
  std::optional<ImuModel> imu_;
  std::optional<GnssModel> gnss_;
  std::optional<RouteFollower> route_;
  EventQueue events_;
  robot_driver::emulation::ReadingSink* sink_ = nullptr;
  SimObserver* observer_ = nullptr;
  double t_ = 0.0;
  double last_command_ = 0.0;
  std::map<std::string, uint64_t> counts_;
  uint64_t rejected_commands_ = 0;
  uint64_t ignored_commands_ = 0;
};

}  // namespace robot_sim
