#pragma once
// A camera of the vision sensor, mounted on the robot; captures rendered frames. Fault names:
// camera_<name> (camera_left) and "cameras"; bias and noise in grey levels.

#include <optional>

#include "robot_sim/devices/device_context.h"
#include "robot_sim/sensors/camera_model.h"

namespace robot_sim {

class CameraDevice {
 public:
  CameraDevice(const CameraParameters& parameters, uint64_t seed);

  std::optional<CameraFrame> capture(const DeviceContext& context);
  const CameraParameters& parameters() const { return parameters_; }
  const std::string& faultName() const { return names_[0]; }

 private:
  CameraParameters parameters_;
  std::vector<std::string> names_;
  RandomStream random_;
  std::optional<CameraFrame> last_;
};

}  // namespace robot_sim
