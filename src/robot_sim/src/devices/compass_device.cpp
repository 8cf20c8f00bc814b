#include "robot_sim/devices/compass_device.h"

namespace robot_sim {

namespace {
const std::vector<std::string> kNames{"compass"};
}

CompassDevice::CompassDevice(const RobotDescription& robot, const CompassParameters& parameters,
                             uint64_t seed)
    : mount_(compassMount(robot).pose),
      model_(parameters),
      random_(seed, "compass"),
      fault_random_(seed, "faults/compass") {}

double CompassDevice::sensedHeadingDeg(const Pose2& pose, const MagneticField& field) const {
  // The compass senses the heading of its own axis: robot.yaml compass.yaw_deg off the robot's.
  return model_.sensedHeadingDeg(pose.yaw + mount_.yaw, pose.transform(mount_.position()), field);
}

void CompassDevice::start(const Pose2& pose, const MagneticField& field) {
  model_.start(sensedHeadingDeg(pose, field));
}

void CompassDevice::integrate(double dt, const Pose2& pose, const MagneticField& field) {
  model_.integrate(dt, sensedHeadingDeg(pose, field));
}

std::optional<robot_driver::emulation::CompassReading> CompassDevice::read(const DeviceContext& c) {
  const FaultEffect f = c.effect(kNames);
  double offset = f.bias;
  if (f.noise_stddev > 0) offset += fault_random_.gaussian(f.noise_stddev);
  const double heading = model_.read(random_, radToDeg(offset));
  if (f.silent) return std::nullopt;
  robot_driver::emulation::CompassReading r;
  r.stamp = c.t;
  r.magnetic_heading_deg = stuck_.apply(f.stuck, heading);
  return r;
}

}  // namespace robot_sim
