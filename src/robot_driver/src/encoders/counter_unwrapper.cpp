#include "robot_driver/encoders/counter_unwrapper.h"

namespace robot_driver {
namespace encoders {

int32_t counterDelta(uint16_t previous, uint16_t current) {
  // Modular difference, then reinterpreted as two's complement.
  const uint16_t forward = static_cast<uint16_t>(current - previous);
  return forward < 0x8000u ? static_cast<int32_t>(forward)
                           : static_cast<int32_t>(forward) - 0x10000;
}

int32_t CounterUnwrapper::update(uint16_t raw) {
  if (!initialised_) {
    initialised_ = true;
    last_raw_ = raw;
    return 0;
  }
  const int32_t delta = counterDelta(last_raw_, raw);
  last_raw_ = raw;
  count_ += delta;
  return delta;
}

}  // namespace encoders
}  // namespace robot_driver
