#pragma once
// The motor/encoder board: wheel samples in (HCTL-2020 counters and dynamo speeds), wheel
// speed setpoints out. Turns samples into forward-positive wheel counts, wheel angles and
// speeds, and odometry increments with covariance, integrated into the odom pose.
//
// Across a gap (an interval longer than the counters' unambiguous travel, see
// WheelCounterTracker) the counts add nothing; the increment is the dynamos' estimate (the
// mean of the two bounding readings times the interval; zero when the dynamos are off or
// distrusted) with, per wheel, the variance of a uniform distribution over every distance
// the wheel could have covered, (max_speed x speed_margin x dt)^2 / 3, added to the usual
// noise: the covariance says the motion is essentially unknown.

#include <cstdint>
#include <functional>
#include <vector>

#include "robot_driver/boards/board_link.h"
#include "robot_driver/encoders/differential_odometry.h"
#include "robot_driver/encoders/wheel_counter_tracker.h"

namespace robot_driver {
namespace boards {

struct EncoderBoardConfig {
  encoders::CounterLimits limits;
  double counts_per_revolution = 2000.0;  // encoder counts per wheel revolution (x gear)
  double wheel_radius = 0.1;              // m
  double track = 0.5;                     // m
  double max_speed = 1.0;                 // m/s, wheel speed commands are limited to it
  encoders::OdometryNoise noise;
  double dynamo_speed_stddev = 0.01;  // m/s, for the twist covariance
  BoardLinkConfig link;
};

struct WheelState {
  double stamp = 0.0;
  int64_t left = 0, right = 0;  // forward-positive counts since start
  uint16_t left_raw = 0, right_raw = 0;
  double left_angle = 0.0, right_angle = 0.0;  // rad
  double left_speed = 0.0, right_speed = 0.0;  // m/s from the dynamos
  uint64_t glitches = 0;
};

struct OdometryStep {
  double start = 0.0, stamp = 0.0;
  encoders::Increment increment;
  encoders::Pose2D pose;  // integrated, in odom
  double linear = 0.0;    // m/s from the dynamos
  double angular = 0.0;   // rad/s
  double linear_variance = 0.0, angular_variance = 0.0;
};

class EncoderBoard {
 public:
  struct Outputs {
    std::function<void(const WheelState&)> on_wheels;
    std::function<void(const OdometryStep&)> on_odometry;  // from the second sample on
  };

  EncoderBoard(const EncoderBoardConfig& config, Outputs outputs);

  void onBytes(const uint8_t* data, std::size_t size, double receive_time);

  // SET_WHEEL_SPEEDS frame; speeds (m/s) are scaled down together if either exceeds
  // max_speed, so the commanded curvature is kept.
  std::vector<uint8_t> wheelSpeedCommand(double left, double right);
  // Wheel speeds (m/s) for a body twist, before limiting.
  static std::pair<double, double> wheelSpeeds(double linear, double angular, double track);

  std::vector<uint8_t> identRequest();
  // See BoardLink::newestHostTime (any thread).
  double newestHostTime() const { return link_.newestHostTime(); }
  // The serial link was (re)opened: the board may have restarted its counters meanwhile,
  // so the counters are followed afresh from the next sample (no motion across the outage).
  void resetCounters();
  uint64_t counterResets() const { return counter_resets_; }  // that dropped a reference
  LinkStats stats() const { return link_.stats(); }
  const encoders::WheelCounterTracker& tracker() const { return tracker_; }

 private:
  void onFrame(const protocol::Frame& frame, double receive_time);

  EncoderBoardConfig config_;
  Outputs outputs_;
  BoardLink link_;
  encoders::WheelCounterTracker tracker_;
  double metres_per_count_;
  bool have_previous_ = false;
  double previous_stamp_ = 0.0;
  double previous_left_speed_ = 0.0, previous_right_speed_ = 0.0;  // m/s, dynamos
  uint64_t counter_resets_ = 0;
  encoders::Pose2D pose_;
};

}  // namespace boards
}  // namespace robot_driver
