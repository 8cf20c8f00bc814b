#pragma once
// What a simulated device sees when it measures: the instant, the world, the robot's true
// motion and the fault schedule. Devices turn it into the readings of
// robot_driver/emulation/device_readings.h.

#include <string>
#include <vector>

#include "robot_sim/faults/fault_schedule.h"
#include "robot_sim/robot/diff_drive.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct DeviceContext {
  double t;
  const World& world;
  const DiffDrive& drive;
  const FaultSchedule& faults;

  FaultEffect effect(const std::vector<std::string>& names) const {
    return faults.effect(names, t);
  }
};

}  // namespace robot_sim
