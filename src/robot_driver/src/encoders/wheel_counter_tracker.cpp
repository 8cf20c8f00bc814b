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

std::optional<int64_t> WheelCounterTracker::wheelDelta(uint16_t previous, uint16_t current,
                                                       double dt, double speed,
                                                       double previous_speed, int direction) const {
  const double limit = limits_.max_speed * limits_.speed_margin * limits_.counts_per_metre * dt +
                       limits_.slack_counts;
  // Predicted motion in counter units from the mean dynamo speed over the interval.
  const double predicted = 0.5 * (speed + previous_speed) * limits_.counts_per_metre * dt *
                           static_cast<double>(direction);
  int64_t delta = counterDelta(previous, current);
  if (limit >= kCounterRange / 2) {
    // Several wraps are possible: take the candidate nearest to the dynamo's prediction.
    const double k = std::round((predicted - static_cast<double>(delta)) / kCounterRange);
    delta += static_cast<int64_t>(k) * 65536;
  }
  if (std::fabs(static_cast<double>(delta)) > limit) return std::nullopt;
  if (limits_.dynamo_check) {
    // The mean speed over the interval lies between the two dynamo readings (speed changes
    // monotonically within one sampling period), plus the tolerance.
    const double scale = limits_.counts_per_metre * dt * static_cast<double>(direction);
    const double a = speed * scale, b = previous_speed * scale;
    const double tolerance =
        limits_.dynamo_tolerance * limits_.counts_per_metre * dt + limits_.slack_counts;
    const double d = static_cast<double>(delta);
    if (d < std::min(a, b) - tolerance || d > std::max(a, b) + tolerance) return std::nullopt;
  }
  return delta;
}

WheelCounterTracker::Update WheelCounterTracker::update(uint16_t left_raw, uint16_t right_raw,
                                                        double stamp, double left_speed,
                                                        double right_speed) {
  Update u;
  const auto anchor = [&] {
    left_raw_ = left_raw;
    right_raw_ = right_raw;
    stamp_ = stamp;
    left_speed_ = left_speed;
    right_speed_ = right_speed;
    consecutive_glitches_ = 0;
  };
  if (!std::isfinite(left_speed)) left_speed = 0.0;
  if (!std::isfinite(right_speed)) right_speed = 0.0;
  if (!initialised_) {
    initialised_ = true;
    anchor();
    u.status = Status::kFirst;
    return u;
  }
  u.dt = stamp - stamp_;
  if (!(u.dt > 0.0)) {
    u.status = Status::kBadStamp;
    return u;
  }
  const auto left =
      wheelDelta(left_raw_, left_raw, u.dt, left_speed, left_speed_, limits_.left_direction);
  const auto right =
      wheelDelta(right_raw_, right_raw, u.dt, right_speed, right_speed_, limits_.right_direction);
  if (!left || !right) {
    u.left_glitch = !left;
    u.right_glitch = !right;
    ++glitches_;
    if (++consecutive_glitches_ >= limits_.resync_after) {
      anchor();
      ++resyncs_;
      u.status = Status::kResynced;
    } else {
      u.status = Status::kGlitch;
    }
    return u;
  }
  u.left_delta = *left * limits_.left_direction;
  u.right_delta = *right * limits_.right_direction;
  left_ += u.left_delta;
  right_ += u.right_delta;
  anchor();
  u.status = Status::kOk;
  return u;
}

}  // namespace encoders
}  // namespace robot_driver
