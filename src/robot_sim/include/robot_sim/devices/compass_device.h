#pragma once
// The Azimuth 314AC on its mast: integrates the compass model's lag between readings and
// produces one heading per period. Fault name "compass"; bias and noise in radians
// (clockwise heading error, like the sensor's own).

#include <optional>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/device_context.h"
#include "robot_sim/sensors/compass_model.h"

namespace robot_sim {

class CompassDevice {
 public:
  CompassDevice(const RobotDescription& robot, const CompassParameters& parameters, uint64_t seed);

  // Settles the lag at the heading sensed at `pose`.
  void start(const Pose2& pose, const MagneticField& field);
  void integrate(double dt, const Pose2& pose, const MagneticField& field);
  std::optional<robot_driver::emulation::CompassReading> read(const DeviceContext& context);

  double sensedHeadingDeg(const Pose2& pose, const MagneticField& field) const;
  const CompassModel& model() const { return model_; }

 private:
  Pose2 mount_;
  CompassModel model_;
  RandomStream random_;
  RandomStream fault_random_;
  StuckValue<double> stuck_;
};

}  // namespace robot_sim
