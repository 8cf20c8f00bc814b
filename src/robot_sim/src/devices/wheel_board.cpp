#include "robot_sim/devices/wheel_board.h"

#include <cmath>

namespace robot_sim {

namespace {
const std::vector<std::string> kEncoderNames{"encoders", "wheels"};
const std::vector<std::string> kDynamoNames{"dynamos", "wheels"};
}  // namespace

WheelBoard::WheelBoard(const RobotDescription& robot, const WheelBoardParameters& parameters,
                       uint64_t seed)
    : robot_(robot),
      parameters_(parameters),
      random_(seed, "wheel_board"),
      fault_random_(seed, "faults/wheel_board") {}

int64_t WheelBoard::countFor(double angle, int direction) const {
  const double counts =
      angle / (2.0 * kPi) * robot_.encoders.counts_per_revolution * robot_.encoders.gear_ratio;
  return direction * static_cast<int64_t>(std::floor(counts));
}

std::optional<robot_driver::emulation::WheelReading> WheelBoard::read(const DeviceContext& c) {
  const FaultEffect enc = c.effect(kEncoderNames), dyn = c.effect(kDynamoNames);
  // Draw the board's own noise every time, so a fault never shifts the later readings.
  const double noise_left = random_.gaussian(parameters_.dynamo_stddev);
  const double noise_right = random_.gaussian(parameters_.dynamo_stddev);
  const bool glitch = random_.bernoulli(parameters_.glitch_probability);
  const uint64_t glitch_bits = random_.next();
  if (enc.silent || dyn.silent) return std::nullopt;

  const uint64_t mask =
      robot_.encoders.counter_bits >= 64 ? ~0ULL : (1ULL << robot_.encoders.counter_bits) - 1;
  auto raw = [&](double angle, int direction) {
    int64_t n = countFor(angle, direction);
    n += std::llround(enc.bias +
                      (enc.noise_stddev > 0 ? fault_random_.gaussian(enc.noise_stddev) : 0.0));
    return static_cast<uint16_t>(static_cast<uint64_t>(n) & mask);
  };
  std::pair<uint16_t, uint16_t> counts{raw(c.drive.leftAngle(), robot_.encoders.left_direction),
                                       raw(c.drive.rightAngle(), robot_.encoders.right_direction)};
  counts = stuck_counts_.apply(enc.stuck, counts);
  if (glitch) {
    ++glitches_;
    const int bit = static_cast<int>(glitch_bits % robot_.encoders.counter_bits);
    uint16_t& target = (glitch_bits >> 32) & 1 ? counts.second : counts.first;
    target = static_cast<uint16_t>(target ^ (1u << bit));
  }

  const double scale = 1.0 + parameters_.dynamo_scale_error;
  auto speed = [&](double rim, double noise) {
    double v = rim * scale + noise + dyn.bias;
    if (dyn.noise_stddev > 0) v += fault_random_.gaussian(dyn.noise_stddev);
    return v;
  };
  std::pair<double, double> speeds{speed(c.drive.leftRimSpeed(), noise_left),
                                   speed(c.drive.rightRimSpeed(), noise_right)};
  speeds = stuck_speeds_.apply(dyn.stuck, speeds);

  robot_driver::emulation::WheelReading r;
  r.stamp = c.t;
  r.left_count = counts.first;
  r.right_count = counts.second;
  r.left_speed = speeds.first;
  r.right_speed = speeds.second;
  return r;
}

}  // namespace robot_sim
