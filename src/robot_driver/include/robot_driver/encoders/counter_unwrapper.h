#pragma once
// The HCTL-2020 holds a 16-bit up/down count that wraps at 2^16. The unwrapper turns the
// sequence of raw readings into a continuous 64-bit count, assuming the wheel moved less
// than half the counter range (32768 counts) between two readings.

#include <cstdint>

namespace robot_driver {
namespace encoders {

// Signed difference current - previous of two 16-bit counter readings, in [-32768, 32767].
int32_t counterDelta(uint16_t previous, uint16_t current);

class CounterUnwrapper {
 public:
  // Feeds one raw reading; returns the signed count change since the previous reading
  // (0 for the first reading).
  int32_t update(uint16_t raw);

  int64_t count() const { return count_; }
  bool initialised() const { return initialised_; }

 private:
  bool initialised_ = false;
  uint16_t last_raw_ = 0;
  int64_t count_ = 0;
};

}  // namespace encoders
}  // namespace robot_driver
