#include "robot_sim/devices/beacon_board.h"

namespace robot_sim {

BeaconBoard::BeaconBoard(const RobotDescription& robot, const BeaconParameters& parameters,
                         std::vector<BeaconEmitter> emitters, uint64_t seed)
    : receivers_(beaconReceiverMounts(robot)),
      parameters_(parameters),
      emitters_(std::move(emitters)),
      random_(seed, "beacons"),
      fault_random_(seed, "faults/beacons"),
      stuck_(receivers_.size() * std::max<std::size_t>(1, emitters_.size())) {
  for (const auto& r : receivers_) names_.push_back({r.name, "beacons"});
}

Eigen::Vector3d BeaconBoard::receiverPosition(std::size_t receiver, const Pose2& pose) const {
  const MountedSensor& m = receivers_[receiver];
  const Eigen::Vector2d p = pose.transform(m.pose.position());
  return {p.x(), p.y(), m.z};
}

std::vector<robot_driver::emulation::BeaconReading> BeaconBoard::read(const DeviceContext& c) {
  std::vector<robot_driver::emulation::BeaconReading> readings;
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const FaultEffect f = c.effect(names_[r]);
    const Eigen::Vector3d rx = receiverPosition(r, c.drive.pose());
    for (std::size_t e = 0; e < emitters_.size(); ++e) {
      BeaconMeasurement m = measureBeacon(c.world, rx, emitters_[e].position, parameters_, random_);
      if (m.occluded) ++occlusions_;
      double range = m.range + f.bias;
      if (f.noise_stddev > 0) range += fault_random_.gaussian(f.noise_stddev);
      const auto held = stuck_[r * emitters_.size() + e].apply(f.stuck, {range, m.valid});
      if (f.silent) continue;
      robot_driver::emulation::BeaconReading reading;
      reading.stamp = c.t;
      reading.receiver = static_cast<uint8_t>(r);
      reading.emitter = static_cast<uint8_t>(e);
      reading.valid = held.second;
      reading.range = held.second ? std::max(0.0, held.first) : 0.0;
      readings.push_back(reading);
    }
  }
  return readings;
}

}  // namespace robot_sim
