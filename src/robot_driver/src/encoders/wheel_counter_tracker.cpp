#include "robot_driver/encoders/wheel_counter_tracker.h"

#include <algorithm>
#include <cmath>

#include "robot_driver/encoders/counter_unwrapper.h"

namespace robot_driver {
namespace encoders {
namespace {

constexpr double kCounterRange = 65536.0;

}  // namespace

std::optional<std::string> checkReadRate(const CounterLimits& limits, double read_rate) {
  if (!(read_rate > 0.0)) return std::string("the encoder read rate must be positive");
  const double per_read =
      limits.max_speed * limits.speed_margin * limits.counts_per_metre / read_rate +
      limits.slack_counts;
  if (per_read >= kCounterRange / 2) {
    return "at " + std::to_string(read_rate) + " Hz the wheels can move " +
           std::to_string(per_read) +
           " counts between readings (max_speed x speed_margin), more than half the 16-bit "
           "counter range (32768): read the counters at least " +
           std::to_string(read_rate * per_read / (kCounterRange / 2)) + " Hz";
  }
  return std::nullopt;
}

WheelCounterTracker::WheelCounterTracker(const CounterLimits& limits) : limits_(limits) {}

void WheelCounterTracker::reset() {
  initialised_ = false;
  consecutive_glitches_ = 0;
}

double WheelCounterTracker::travelLimit(double dt) const {
  return limits_.max_speed * limits_.speed_margin * limits_.counts_per_metre * dt +
         limits_.slack_counts;
}

double WheelCounterTracker::unambiguousInterval() const {
  return (kCounterRange / 2 - limits_.slack_counts) /
         (limits_.max_speed * limits_.speed_margin * limits_.counts_per_metre);
}

WheelCounterTracker::WheelDelta WheelCounterTracker::wheelDelta(uint16_t previous, uint16_t current,
                                                                double dt, double speed,
                                                                double previous_speed,
                                                                int direction) const {
  const double limit = travelLimit(dt);  // below half the counter range (no gap)
  const double scale = limits_.counts_per_metre * dt * static_cast<double>(direction);
  WheelDelta w;
  w.delta = counterDelta(previous, current);
  const double d = static_cast<double>(w.delta);
  if (std::fabs(d) > limit) {
    w.verdict = Verdict::kTooFast;
  } else if (limits_.dynamo_check) {
    // The mean speed over the interval lies between the two dynamo readings (speed changes
    // monotonically within one sampling period), plus the tolerance.
    const double a = speed * scale, b = previous_speed * scale;
    const double tolerance =
        limits_.dynamo_tolerance * limits_.counts_per_metre * dt + limits_.slack_counts;
    if (d < std::min(a, b) - tolerance || d > std::max(a, b) + tolerance) {
      w.verdict = Verdict::kDynamoMismatch;
    }
  }
  return w;
}

WheelCounterTracker::Update WheelCounterTracker::update(uint16_t left_raw, uint16_t right_raw,
                                                        double stamp, double left_speed,
                                                        double right_speed) {
  Update u;
  if (!std::isfinite(left_speed)) left_speed = 0.0;
  if (!std::isfinite(right_speed)) right_speed = 0.0;
  const auto anchor = [&] {
    left_raw_ = left_raw;
    right_raw_ = right_raw;
    stamp_ = stamp;
    left_speed_ = left_speed;
    right_speed_ = right_speed;
    consecutive_glitches_ = 0;
  };
  const auto glitch = [&] {
    ++glitches_;
    if (++consecutive_glitches_ >= limits_.resync_after) {
      anchor();
      ++resyncs_;
      u.status = Status::kResynced;
    } else {
      u.status = Status::kGlitch;
    }
  };
  if (!initialised_) {
    initialised_ = true;
    anchor();
    u.status = Status::kFirst;
    return u;
  }
  u.dt = stamp - stamp_;
  if (!(u.dt > 0.0)) {
    u.status = Status::kBadStamp;
    if (++consecutive_glitches_ >= limits_.resync_after) {  // e.g. the board clock restarted
      anchor();
      ++resyncs_;
      u.status = Status::kResynced;
    }
    return u;
  }
  if (travelLimit(u.dt) >= kCounterRange / 2) {
    // The wheels may have wrapped any number of times: resynchronise, do not guess.
    anchor();
    ++gaps_;
    u.status = Status::kGap;
    return u;
  }
  const WheelDelta left =
      wheelDelta(left_raw_, left_raw, u.dt, left_speed, left_speed_, limits_.left_direction);
  const WheelDelta right =
      wheelDelta(right_raw_, right_raw, u.dt, right_speed, right_speed_, limits_.right_direction);
  const bool too_fast = left.verdict == Verdict::kTooFast || right.verdict == Verdict::kTooFast;
  const bool mismatch = !too_fast && (left.verdict == Verdict::kDynamoMismatch ||
                                      right.verdict == Verdict::kDynamoMismatch);
  u.left_glitch = left.verdict != Verdict::kOk;
  u.right_glitch = right.verdict != Verdict::kOk;
  if (too_fast) {
    glitch();
    return u;
  }
  if (mismatch && dynamo_trusted_) {
    if (consecutive_glitches_ + 1 < limits_.resync_after) {
      glitch();
      return u;
    }
    dynamo_trusted_ = false;  // the counts persist: believe them, not the dynamo
  }
  if (mismatch) {
    u.dynamo_disagreement = true;
    ++dynamo_disagreements_;
  } else {
    dynamo_trusted_ = true;
  }
  u.left_glitch = u.right_glitch = false;
  u.left_delta = left.delta * limits_.left_direction;
  u.right_delta = right.delta * limits_.right_direction;
  left_ += u.left_delta;
  right_ += u.right_delta;
  anchor();
  u.status = Status::kOk;
  return u;
}

}  // namespace encoders
}  // namespace robot_driver
