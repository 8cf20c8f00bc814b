#pragma once
// Follows both wheels' HCTL-2020 counters from sample to sample: unwraps the 16-bit values,
// converts them to forward-positive counts, and rejects impossible jumps (glitches).
//
// A sample is a glitch when either wheel moved more than the robot can (max speed times a
// margin, over the time since the last accepted sample), or, with dynamo checking on, when
// the counts imply a mean speed outside the two dynamo readings that bound the interval, by
// more than the tolerance: both sensors sit on
// the same shaft, so a wrong byte read from the counter (the classic +-256 jump of an 8-bit
// bus read during a carry) shows up as a disagreement even when it stays below the speed
// limit. A glitch leaves the reference sample unchanged, so the next good sample carries
// the whole motion; after `resync_after` glitches (or stale stamps) in a row the tracker
// re-anchors on the current sample (the board was reset, or the counters were cleared).
//
// A dynamo can fail too. When the only objection to `resync_after` samples in a row is the
// dynamo, the counts are plausible and persistent: the dynamo is distrusted, the sample is
// accepted (with its whole motion) and so are the following ones, flagged as dynamo
// disagreements, until the dynamo agrees with the counts again.
//
// Wrap-around: between two samples the counter is ambiguous modulo 2^16. While the robot
// cannot move half the counter range (32768 counts) in the elapsed time, even at max_speed
// times the margin, the shortest signed difference is the motion. A longer interval (lost
// samples, a stalled link) is a gap: the number of wraps cannot be known, so the tracker
// does not guess it. It re-anchors on the sample, reports kGap with the interval, and adds
// no counts; the caller decides what motion to report (EncoderBoard: the dynamos' estimate
// with a covariance covering every reachable motion).
//
// reset() forgets the reference (a reconnected link: the board may have been reset while
// the link was down); the next sample is a first sample again.

#include <cstdint>
#include <optional>
#include <string>

namespace robot_driver {
namespace encoders {

struct CounterLimits {
  double counts_per_metre = 0.0;  // counts_per_revolution * gear_ratio / (2 pi radius)
  double max_speed = 1.0;         // m/s, fastest the wheels can turn
  double speed_margin = 1.5;      // factor on max_speed before a jump counts as a glitch
  double slack_counts = 4.0;      // counts always allowed (quantisation, latch jitter)
  bool dynamo_check = true;
  double dynamo_tolerance = 0.3;  // m/s allowed outside the dynamo readings' span
  int resync_after = 3;           // consecutive glitches that re-anchor the counters
  int left_direction = 1;         // +1 if the count grows when the wheel drives forward
  int right_direction = 1;
};

// Empty if `read_rate` (Hz) lets the counters follow the robot at every reachable speed;
// else why not (the motion per reading at max speed times the margin must stay below
// half the counter range).
std::optional<std::string> checkReadRate(const CounterLimits& limits, double read_rate);

class WheelCounterTracker {
 public:
  enum class Status : uint8_t {
    kFirst,     // first sample: reference only
    kOk,        // accepted
    kGlitch,    // rejected; the reference is kept
    kResynced,  // re-anchored after repeated glitches; no motion reported
    kBadStamp,  // stamp not after the last accepted one; rejected
    kGap,       // interval beyond the unambiguous travel: re-anchored, no counts reported
  };
  struct Update {
    Status status = Status::kFirst;
    int64_t left_delta = 0;  // forward-positive counts since the last accepted sample
    int64_t right_delta = 0;
    double dt = 0.0;  // s since the last accepted sample
    bool left_glitch = false;
    bool right_glitch = false;
    bool dynamo_disagreement = false;  // accepted although the dynamo speeds contradict it
  };

  explicit WheelCounterTracker(const CounterLimits& limits);

  // stamp: s, only its differences matter (the board's clock); speeds: dynamo rim speeds,
  // m/s, forward positive.
  Update update(uint16_t left_raw, uint16_t right_raw, double stamp, double left_speed,
                double right_speed);

  // Forgets the reference sample; the cumulative counts and the statistics are kept.
  void reset();

  // s: the longest interval over which the wrap count is unambiguous (half the counter
  // range at max_speed x speed_margin, less the slack).
  double unambiguousInterval() const;

  int64_t left() const { return left_; }  // forward-positive cumulative counts
  int64_t right() const { return right_; }
  uint64_t glitches() const { return glitches_; }
  uint64_t resyncs() const { return resyncs_; }
  uint64_t gaps() const { return gaps_; }
  uint64_t dynamoDisagreements() const { return dynamo_disagreements_; }
  bool dynamoTrusted() const { return dynamo_trusted_; }
  const CounterLimits& limits() const { return limits_; }

 private:
  enum class Verdict : uint8_t { kOk, kTooFast, kDynamoMismatch };
  struct WheelDelta {
    int64_t delta = 0;  // counter units
    Verdict verdict = Verdict::kOk;
  };
  WheelDelta wheelDelta(uint16_t previous, uint16_t current, double dt, double speed,
                        double previous_speed, int direction) const;
  double travelLimit(double dt) const;  // counts a wheel can move in dt, with the margin

  CounterLimits limits_;
  bool initialised_ = false;
  uint16_t left_raw_ = 0, right_raw_ = 0;
  double stamp_ = 0.0;
  double left_speed_ = 0.0, right_speed_ = 0.0;
  int64_t left_ = 0, right_ = 0;
  int consecutive_glitches_ = 0;
  uint64_t glitches_ = 0;
  uint64_t resyncs_ = 0;
  uint64_t gaps_ = 0;
  bool dynamo_trusted_ = true;
  uint64_t dynamo_disagreements_ = 0;
};

}  // namespace encoders
}  // namespace robot_driver
