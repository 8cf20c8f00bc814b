#include "robot_sim/devices/camera_device.h"

namespace robot_sim {

CameraDevice::CameraDevice(const CameraParameters& parameters, uint64_t seed)
    : parameters_(parameters),
      names_{"camera_" + parameters.name, "cameras"},
      random_(seed, "camera/" + parameters.name) {}

std::optional<CameraFrame> CameraDevice::capture(const DeviceContext& c) {
  const FaultEffect f = c.effect(names_);
  if (f.silent) return std::nullopt;
  if (f.stuck && last_) {
    CameraFrame frame = *last_;
    frame.stamp = c.t;
    return frame;
  }
  CameraFrame frame;
  const Pose2 pose = c.drive.pose().compose(parameters_.mount);
  renderCamera(c.world, pose, parameters_, random_, frame, f.bias, f.noise_stddev);
  frame.stamp = c.t;
  last_ = frame;
  return frame;
}

}  // namespace robot_sim
