#pragma once
// Board time -> host time. Every board frame carries the microsecond time of its measurement
// on the board's free-running 32-bit clock. BoardClock unwraps that clock and estimates its
// offset to the host clock as the minimum of (receive time - board time) over a sliding
// window: the frame with the least transport delay bounds the offset best, and the window
// follows slow drift between the two oscillators. A stamp is never later than the receive
// time of the frame it came with.

#include <cstdint>
#include <deque>

namespace robot_driver {
namespace timing {

// The board's 32-bit microsecond clock reading at `seconds` (modulo 2^32 us). The emulators
// use it to encode simulated stamps.
uint32_t toBoardMicros(double seconds);

class BoardClock {
 public:
  // window: seconds of host time over which the minimum delay is taken.
  // max_backstep: a board time that goes back by more than this (s) means the board reset.
  explicit BoardClock(double window = 30.0, double max_backstep = 0.5);

  // Host time of the measurement stamped board_us, in a frame received at host_receive.
  double toHost(uint32_t board_us, double host_receive);

  // Times the estimate was restarted (board reset, host clock jumped back).
  uint64_t resets() const { return resets_; }
  // Current offset host - board (s) and the delay of the last frame above it (s).
  double offset() const { return samples_.empty() ? 0.0 : samples_.front().offset; }
  double lastDelay() const { return last_delay_; }
  // The unwrapped board time of the last toHost() call, s: exact intervals between frames.
  double boardSeconds() const { return static_cast<double>(board_us_) * 1e-6; }

 private:
  struct Sample {
    double host;
    double offset;
  };
  void restart();

  double window_;
  int64_t max_backstep_us_;
  bool initialised_ = false;
  uint32_t last_board_us_ = 0;
  int64_t board_us_ = 0;  // unwrapped
  double last_host_ = 0.0;
  std::deque<Sample> samples_;  // increasing offsets: front is the window's minimum
  uint64_t resets_ = 0;
  double last_delay_ = 0.0;
};

}  // namespace timing
}  // namespace robot_driver
