// The wheel counter tracker on arbitrary sample sequences (raw 16-bit counters, stamps
// that may stall, run backwards or jump, dynamo speeds including NaN). Invariants: no
// motion is invented (a sample that is not accepted moves nothing, and the cumulative
// counts are the sum of the reported increments), an accepted increment is congruent to
// the raw counter difference modulo 2^16 and bounded by the speed limit over its interval,
// and without wrap ambiguity it is the shortest counter difference.
#include <cmath>
#include <cstdlib>

#include "fuzz_checks.h"
#include "robot_driver/encoders/wheel_counter_tracker.h"

using namespace robot_driver;
using Tracker = encoders::WheelCounterTracker;

namespace {

fuzz::Tally tally("wheel_counter_tracker");

constexpr std::size_t kConfigBytes = 4;
constexpr std::size_t kSampleBytes = 8;

int64_t shortestDifference(uint16_t from, uint16_t to) {
  const int64_t d = (int64_t(to) - int64_t(from)) & 0xFFFF;
  return d >= 32768 ? d - 65536 : d;
}

double speedOf(uint8_t b) {
  if (b == 0xFF) return std::nan("");
  if (b == 0xFE) return HUGE_VAL;
  return (int8_t(b)) * 0.02;  // m/s, about +-2.5
}

void checkWheel(int64_t delta, int direction, uint16_t anchor_raw, uint16_t raw, double limit) {
  const int64_t counter_delta = delta * direction;
  fuzz::require(((counter_delta - shortestDifference(anchor_raw, raw)) % 65536) == 0,
                "increment not congruent to the counter difference");
  fuzz::require(std::fabs(double(delta)) <= limit + 1e-6, "increment above the speed limit");
  if (limit < 32768.0) {
    fuzz::require(counter_delta == shortestDifference(anchor_raw, raw),
                  "unambiguous increment is not the shortest counter difference");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  ++tally.inputs;
  if (size < kConfigBytes) return 0;
  encoders::CounterLimits limits;
  limits.counts_per_metre = 500.0 + 100.0 * data[0];  // up to ~26000 counts/m
  limits.max_speed = 0.1 + 0.02 * (data[1] & 0x7F);
  limits.dynamo_check = data[1] & 0x80;
  limits.resync_after = 1 + data[2] % 5;
  limits.left_direction = (data[3] & 1) ? -1 : 1;
  limits.right_direction = (data[3] & 2) ? -1 : 1;
  Tracker tracker(limits);

  bool anchored = false;
  uint16_t anchor_left = 0, anchor_right = 0;
  double anchor_stamp = 0.0, stamp = 0.0;
  int64_t left = 0, right = 0;
  for (std::size_t i = kConfigBytes; i + kSampleBytes <= size; i += kSampleBytes) {
    const uint8_t* s = data + i;
    const uint16_t left_raw = uint16_t(s[0] | (s[1] << 8));
    const uint16_t right_raw = uint16_t(s[2] | (s[3] << 8));
    // Stamp step: -1.28 .. 1.27 s, times 100 when the top bit of s[5] is set (long gaps).
    const double step = int8_t(s[4]) * 0.01 * ((s[5] & 0x80) ? 100.0 : 1.0);
    stamp += step;
    const Tracker::Update u =
        tracker.update(left_raw, right_raw, stamp, speedOf(s[6]), speedOf(s[7]));
    if (u.status == Tracker::Status::kOk) {
      fuzz::require(anchored, "accepted before a reference sample");
      fuzz::require(u.dt > 0.0 && std::fabs(u.dt - (stamp - anchor_stamp)) < 1e-9,
                    "accepted interval is the time since the last accepted sample");
      const double limit = limits.max_speed * limits.speed_margin * limits.counts_per_metre * u.dt +
                           limits.slack_counts;
      checkWheel(u.left_delta, limits.left_direction, anchor_left, left_raw, limit);
      checkWheel(u.right_delta, limits.right_direction, anchor_right, right_raw, limit);
      ++tally.valid;
    } else {
      fuzz::require(u.left_delta == 0 && u.right_delta == 0, "motion from a rejected sample");
      ++tally.invalid_rejected;
    }
    left += u.left_delta;
    right += u.right_delta;
    fuzz::require(tracker.left() == left && tracker.right() == right,
                  "cumulative counts are not the sum of the increments");
    // A gap re-anchors too: the tracker resynchronises on it instead of guessing wraps.
    if (u.status == Tracker::Status::kOk || u.status == Tracker::Status::kFirst ||
        u.status == Tracker::Status::kResynced || u.status == Tracker::Status::kGap) {
      anchored = true;
      anchor_left = left_raw;
      anchor_right = right_raw;
      anchor_stamp = stamp;
    }
  }
  return 0;
}
