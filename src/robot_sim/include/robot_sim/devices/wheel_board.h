#pragma once
// The encoder board: the HCTL-2020 16-bit up/down counters of the two HEDS-5500 encoders and
// the dynamo (tachogenerator) speeds, latched together. Counts are exact quadrature counts of
// the wheels' rotation (slip makes them disagree with the ground motion, not noise); the
// dynamos read the rotation speed with noise and an optional scale error.
//
// Fault names: "encoders" (counts; bias and noise in counts) and "dynamos" (speeds, m/s),
// both also answer to "wheels". Silence on either silences the board: they share one frame.

#include <cstdint>
#include <optional>

#include "robot_driver/emulation/device_readings.h"
#include "robot_sim/devices/device_context.h"

namespace robot_sim {

struct WheelBoardParameters {
  double dynamo_stddev = 0.005;     // m/s; App. C says "precisely", the figure is ours
  double dynamo_scale_error = 0.0;  // fraction
  double glitch_probability = 0.0;  // per reading: one random bit of one counter flips
};

class WheelBoard {
 public:
  WheelBoard(const RobotDescription& robot, const WheelBoardParameters& parameters, uint64_t seed);

  std::optional<robot_driver::emulation::WheelReading> read(const DeviceContext& context);
  // The exact (unwrapped, signed) count of a wheel for a rotation angle.
  int64_t countFor(double angle, int direction) const;
  uint64_t glitches() const { return glitches_; }

 private:
  RobotDescription robot_;
  WheelBoardParameters parameters_;
  RandomStream random_;
  RandomStream fault_random_;
  StuckValue<std::pair<uint16_t, uint16_t>> stuck_counts_;
  StuckValue<std::pair<double, double>> stuck_speeds_;
  uint64_t glitches_ = 0;
};

}  // namespace robot_sim
