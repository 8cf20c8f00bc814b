#include "robot_driver/boards/encoder_board.h"

#include <algorithm>
#include <cmath>

namespace robot_driver {
namespace boards {

namespace p = protocol;
using Status = encoders::WheelCounterTracker::Status;

EncoderBoard::EncoderBoard(const EncoderBoardConfig& config, Outputs outputs)
    : config_(config),
      outputs_(std::move(outputs)),
      link_(p::BoardId::kMotor, config.link,
            [this](const p::Frame& f, double t) { onFrame(f, t); }),
      tracker_(config.limits),
      metres_per_count_(2.0 * M_PI * config.wheel_radius / config.counts_per_revolution) {}

void EncoderBoard::onBytes(const uint8_t* data, std::size_t size, double receive_time) {
  link_.onBytes(data, size, receive_time);
}

void EncoderBoard::onFrame(const p::Frame& f, double receive_time) {
  if (f.type != p::msg::kWheelSample) {
    return link_.reject("unknown message type " + std::to_string(f.type));
  }
  const auto d = p::decodeWheelSample(f.payload);
  if (!d.ok()) return link_.reject(std::string("WHEEL_SAMPLE: ") + p::payloadErrorName(d.error));
  const p::WheelSample& s = *d.value;
  const double stamp = link_.stamp(s.time_us, receive_time);
  const double vl = s.left_speed_mm_s * 1e-3, vr = s.right_speed_mm_s * 1e-3;
  // Intervals from the board's clock: exact, unlike host stamps while the offset settles.
  const auto u = tracker_.update(s.left_count, s.right_count, link_.boardSeconds(), vl, vr);
  switch (u.status) {
    case Status::kGlitch:
      link_.reject(u.left_glitch && u.right_glitch ? "counter glitch (both wheels)"
                   : u.left_glitch                 ? "counter glitch (left wheel)"
                                                   : "counter glitch (right wheel)");
      return;
    case Status::kResynced:
      link_.reject("counter glitch, counters re-anchored");
      // No motion across the discontinuity; the next increment starts here.
      have_previous_ = true;
      previous_stamp_ = stamp;
      previous_left_speed_ = vl;
      previous_right_speed_ = vr;
      return;
    case Status::kBadStamp:
      link_.reject("wheel sample not newer than the last one (board clock)");
      return;
    case Status::kGap:
      link_.reject("gap beyond the counters' unambiguous travel, counters re-anchored");
      break;
    case Status::kFirst:
    case Status::kOk:
      break;
  }
  if (u.dynamo_disagreement) link_.reject("dynamo speeds disagree with the counters (kept counts)");

  WheelState w;
  w.stamp = stamp;
  w.left = tracker_.left();
  w.right = tracker_.right();
  w.left_raw = s.left_count;
  w.right_raw = s.right_count;
  const double rad_per_count = 2.0 * M_PI / config_.counts_per_revolution;
  w.left_angle = static_cast<double>(w.left) * rad_per_count;
  w.right_angle = static_cast<double>(w.right) * rad_per_count;
  w.left_speed = vl;
  w.right_speed = vr;
  w.glitches = tracker_.glitches();
  if (outputs_.on_wheels) outputs_.on_wheels(w);

  if (have_previous_ && (u.status == Status::kOk || u.status == Status::kGap)) {
    OdometryStep o;
    o.start = previous_stamp_;
    o.stamp = stamp;
    double left = static_cast<double>(u.left_delta) * metres_per_count_;
    double right = static_cast<double>(u.right_delta) * metres_per_count_;
    encoders::OdometryNoise noise = config_.noise;
    if (u.status == Status::kGap) {
      const bool dynamos = config_.limits.dynamo_check && tracker_.dynamoTrusted();
      left = dynamos ? 0.5 * (vl + previous_left_speed_) * u.dt : 0.0;
      right = dynamos ? 0.5 * (vr + previous_right_speed_) * u.dt : 0.0;
      const double reach = config_.limits.max_speed * config_.limits.speed_margin * u.dt;
      noise.quantisation_variance += reach * reach / 3.0;
    }
    o.increment = encoders::odometryIncrement(left, right, config_.track, noise);
    encoders::integrate(pose_, o.increment);
    o.pose = pose_;
    o.linear = 0.5 * (vl + vr);
    o.angular = (vr - vl) / config_.track;
    const double var = config_.dynamo_speed_stddev * config_.dynamo_speed_stddev;
    o.linear_variance = 0.5 * var;
    o.angular_variance = 2.0 * var / (config_.track * config_.track);
    if (outputs_.on_odometry) outputs_.on_odometry(o);
  }
  have_previous_ = true;
  previous_stamp_ = stamp;
  previous_left_speed_ = vl;
  previous_right_speed_ = vr;
}

void EncoderBoard::resetCounters() {
  if (have_previous_) ++counter_resets_;  // a reference was dropped (not the first connection)
  tracker_.reset();
  have_previous_ = false;
}

std::pair<double, double> EncoderBoard::wheelSpeeds(double linear, double angular, double track) {
  return {linear - 0.5 * angular * track, linear + 0.5 * angular * track};
}

std::vector<uint8_t> EncoderBoard::wheelSpeedCommand(double left, double right) {
  if (!std::isfinite(left) || !std::isfinite(right)) left = right = 0.0;
  const double fastest = std::max(std::fabs(left), std::fabs(right));
  if (fastest > config_.max_speed) {
    left *= config_.max_speed / fastest;
    right *= config_.max_speed / fastest;
  }
  const auto mm = [](double v) {
    return static_cast<int16_t>(std::clamp(std::lround(v * 1000.0), -32768L, 32767L));
  };
  return link_.command(p::msg::kSetWheelSpeeds, p::encode(p::WheelSpeeds{mm(left), mm(right)}),
                       false);
}

std::vector<uint8_t> EncoderBoard::identRequest() { return link_.identRequest(); }

}  // namespace boards
}  // namespace robot_driver
