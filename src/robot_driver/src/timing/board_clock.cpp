#include "robot_driver/timing/board_clock.h"

#include <cmath>

namespace robot_driver {
namespace timing {

uint32_t toBoardMicros(double seconds) {
  const int64_t us = std::llround(seconds * 1e6);
  return static_cast<uint32_t>(static_cast<uint64_t>(us));  // two's complement: modulo 2^32
}

BoardClock::BoardClock(double window, double max_backstep)
    : window_(window), max_backstep_us_(static_cast<int64_t>(max_backstep * 1e6)) {}

void BoardClock::restart() {
  initialised_ = false;
  samples_.clear();
  ++resets_;
}

double BoardClock::toHost(uint32_t board_us, double host_receive) {
  if (initialised_) {
    const int32_t step = static_cast<int32_t>(board_us - last_board_us_);
    if (step < -max_backstep_us_ || host_receive < last_host_) restart();
  }
  if (!initialised_) {
    initialised_ = true;
    board_us_ = board_us;
  } else {
    board_us_ += static_cast<int32_t>(board_us - last_board_us_);
  }
  last_board_us_ = board_us;
  last_host_ = host_receive;

  const double board = static_cast<double>(board_us_) * 1e-6;
  const Sample sample{host_receive, host_receive - board};
  while (!samples_.empty() && samples_.back().offset >= sample.offset) samples_.pop_back();
  samples_.push_back(sample);
  while (samples_.front().host < host_receive - window_) samples_.pop_front();
  const double stamp = board + samples_.front().offset;
  last_delay_ = host_receive - stamp;
  return stamp;
}

}  // namespace timing
}  // namespace robot_driver
