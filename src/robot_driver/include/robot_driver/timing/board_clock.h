#pragma once
// Board time -> host time. Every board frame carries the microsecond time of its measurement
// on the board's free-running 32-bit clock. BoardClock unwraps that clock and estimates its
// offset to the host clock from two kinds of samples:
//  - one-way: a frame measured at board time b and received at host time r bounds the offset
//    from above (offset <= r - b: nothing is received before it is measured); the minimum
//    over a sliding window is the tightest bound;
//  - round trips (NTP-style): the board answers a request sent at host time s with its time
//    b, received at r. The offset lies within (s + r) / 2 - b +- (r - s) / 2. Answers that
//    took longer than max_round_trip (a loaded host, a busy line) are rejected as late; of
//    the others the estimate keeps the one whose error bound, half its round trip plus the
//    drift the oscillators may have accumulated since (max_drift x age), is the smallest.
// The stamp uses the round-trip estimate, capped by the one-way bound, so a stamp is never
// later than the receive time of the frame it came with, and late samples of any kind (a
// machine that stays loaded longer than the window) cannot pull stamps late.

#include <cstdint>
#include <deque>

namespace robot_driver {
namespace timing {

// The board's 32-bit microsecond clock reading at `seconds` (modulo 2^32 us). The emulators
// use it to encode simulated stamps.
uint32_t toBoardMicros(double seconds);

// The time t nearest to `reference` with toBoardMicros(t) == board_us: a board clock known
// to run on the host's time base (a simulator), unwrapped within +-2^31 us (35 min).
double unwrapNear(uint32_t board_us, double reference);

struct BoardClockConfig {
  double window = 30.0;          // s of host time over which the one-way minimum is taken
  double max_backstep = 0.5;     // s; a board time going back further means the board reset
  double max_round_trip = 0.05;  // s; longer request/answer round trips are rejected as late
  double max_drift = 1e-4;       // s/s between the two oscillators (100 ppm): ages a sample
};

class BoardClock {
 public:
  explicit BoardClock(const BoardClockConfig& config = {});

  // Host time of the measurement stamped board_us, in a frame received at host_receive.
  double toHost(uint32_t board_us, double host_receive);
  // The board answered a request sent at host_sent with its time board_us, received at
  // host_receive. False when the sample is rejected (late, or inconsistent with the others).
  bool onRoundTrip(uint32_t board_us, double host_sent, double host_receive);

  // Times the estimate was restarted (board reset, host clock jumped back).
  uint64_t resets() const { return resets_; }
  uint64_t roundTrips() const { return round_trips_; }           // accepted
  uint64_t lateRoundTrips() const { return late_round_trips_; }  // rejected
  // Current offset host - board (s) and the delay of the last frame above it (s).
  double offset() const { return offset_; }
  double lastDelay() const { return last_delay_; }
  // Error bound of the round-trip estimate at the last sample (s); 0 without one.
  double errorBound() const { return error_bound_; }
  // The unwrapped board time of the last call, s: exact intervals between frames.
  double boardSeconds() const { return static_cast<double>(board_us_) * 1e-6; }

 private:
  struct OneWay {
    double host;
    double offset;
  };
  struct RoundTrip {
    double host;    // receive time
    double offset;  // midpoint estimate
    double half_delay;
  };
  void restart();
  // Unwraps board_us (restarting on a board reset or a host time going back); board seconds.
  double unwrap(uint32_t board_us, double host_receive);
  void addOneWay(double board, double host_receive);
  // The offset for stamps at host time `now`.
  double estimate(double now);

  BoardClockConfig config_;
  int64_t max_backstep_us_;
  bool initialised_ = false;
  uint32_t last_board_us_ = 0;
  int64_t board_us_ = 0;  // unwrapped
  double last_host_ = 0.0;
  std::deque<OneWay> one_way_;        // increasing offsets: front is the window's minimum
  std::deque<RoundTrip> round_trip_;  // the latest accepted, oldest first
  uint64_t resets_ = 0;
  uint64_t round_trips_ = 0;
  uint64_t late_round_trips_ = 0;
  double offset_ = 0.0;
  double last_delay_ = 0.0;
  double error_bound_ = 0.0;
};

}  // namespace timing
}  // namespace robot_driver
