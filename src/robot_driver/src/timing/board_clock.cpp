#include "robot_driver/timing/board_clock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robot_driver {
namespace timing {

namespace {
constexpr std::size_t kRoundTripsKept = 16;  // at 2 s per request: the last half minute
}  // namespace

uint32_t toBoardMicros(double seconds) {
  const int64_t us = std::llround(seconds * 1e6);
  return static_cast<uint32_t>(static_cast<uint64_t>(us));  // two's complement: modulo 2^32
}

double unwrapNear(uint32_t board_us, double reference) {
  const int32_t ahead = static_cast<int32_t>(board_us - toBoardMicros(reference));
  return static_cast<double>(std::llround(reference * 1e6) + ahead) * 1e-6;
}

BoardClock::BoardClock(const BoardClockConfig& config)
    : config_(config), max_backstep_us_(static_cast<int64_t>(config.max_backstep * 1e6)) {}

void BoardClock::restart() {
  initialised_ = false;
  one_way_.clear();
  round_trip_.clear();
  error_bound_ = 0.0;
  ++resets_;
}

double BoardClock::unwrap(uint32_t board_us, double host_receive) {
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
  return static_cast<double>(board_us_) * 1e-6;
}

void BoardClock::addOneWay(double board, double host_receive) {
  const OneWay sample{host_receive, host_receive - board};
  while (!one_way_.empty() && one_way_.back().offset >= sample.offset) one_way_.pop_back();
  one_way_.push_back(sample);
  while (one_way_.front().host < host_receive - config_.window) one_way_.pop_front();
}

double BoardClock::estimate(double now) {
  const double bound = one_way_.front().offset;
  double best = std::numeric_limits<double>::infinity();
  double offset = bound;
  for (const RoundTrip& r : round_trip_) {
    const double error = r.half_delay + config_.max_drift * (now - r.host);
    if (error < best) {
      best = error;
      offset = r.offset;
    }
  }
  error_bound_ = round_trip_.empty() ? 0.0 : best;
  offset_ = std::min(offset, bound);
  return offset_;
}

double BoardClock::toHost(uint32_t board_us, double host_receive) {
  const double board = unwrap(board_us, host_receive);
  addOneWay(board, host_receive);
  const double stamp = board + estimate(host_receive);
  last_delay_ = host_receive - stamp;
  return stamp;
}

bool BoardClock::onRoundTrip(uint32_t board_us, double host_sent, double host_receive) {
  // An answer far older than the last frame is stale (to an earlier request), not a reset.
  if (initialised_ && static_cast<int32_t>(board_us - last_board_us_) < -max_backstep_us_) {
    ++late_round_trips_;
    return false;
  }
  const double board = unwrap(board_us, host_receive);
  addOneWay(board, host_receive);  // an answer is also received after it was sent
  const double delay = host_receive - host_sent;
  const RoundTrip sample{host_receive, 0.5 * (host_sent + host_receive) - board, 0.5 * delay};
  // Late, or impossible: the true offset is at most the one-way bound, so an interval
  // entirely above it belongs to another request (an answer to an earlier one, delayed).
  const bool accept = delay >= 0.0 && delay <= config_.max_round_trip &&
                      sample.offset - sample.half_delay <= one_way_.front().offset + 1e-6;
  if (accept) {
    round_trip_.push_back(sample);
    if (round_trip_.size() > kRoundTripsKept) round_trip_.pop_front();
    ++round_trips_;
  } else {
    ++late_round_trips_;
  }
  estimate(host_receive);
  return accept;
}

}  // namespace timing
}  // namespace robot_driver
