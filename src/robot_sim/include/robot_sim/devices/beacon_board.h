#pragma once
// The ultrasonic beacon receivers: each period, every receiver measures its range to every
// emitter (invalid when occluded or out of range). Fault names: the receiver's name from
// robot.yaml (beacon_rx_left, beacon_rx_right) and "beacons"; bias and noise in metres.

#include <vector>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/device_context.h"
#include "robot_sim/sensors/beacon_model.h"
#include "robot_sim/world/world_description.h"

namespace robot_sim {

class BeaconBoard {
 public:
  BeaconBoard(const RobotDescription& robot, const BeaconParameters& parameters,
              std::vector<BeaconEmitter> emitters, uint64_t seed);

  std::vector<robot_driver::emulation::BeaconReading> read(const DeviceContext& context);
  // Position of a receiver (x, y, z) in the map for a robot pose.
  Eigen::Vector3d receiverPosition(std::size_t receiver, const Pose2& pose) const;
  const std::vector<BeaconEmitter>& emitters() const { return emitters_; }
  uint64_t occlusions() const { return occlusions_; }

 private:
  std::vector<MountedSensor> receivers_;
  std::vector<std::vector<std::string>> names_;
  BeaconParameters parameters_;
  std::vector<BeaconEmitter> emitters_;
  RandomStream random_;
  RandomStream fault_random_;
  std::vector<StuckValue<std::pair<double, bool>>> stuck_;
  uint64_t occlusions_ = 0;
};

}  // namespace robot_sim
