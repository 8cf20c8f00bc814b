#pragma once
// Motor control's stop conditions, as pure logic on timestamps (s, any monotonic clock): no
// setpoint for too long (the watchdog, 5.1.3: a stalled navigator must not leave the robot
// driving), no pose, a stale pose, a pose too uncertain to drive on, and the bumper (contact
// belt), which latches until it is released and reset.

#include <cstdint>
#include <string>

namespace planner_quadtree {

struct SafetyMonitorConfig {
  double setpoint_timeout = 1.5;  // s, three motor-control periods of 0.5 s
  double pose_timeout = 1.5;      // s, three fused-pose periods of 0.5 s (6.3.1)
  double max_position_std = 0.5;  // m, sqrt of the larger of var(x), var(y)
  double max_heading_std = 0.35;  // rad, sqrt of var(theta)
};

std::string validateSafetyMonitorConfig(const SafetyMonitorConfig& c);

enum class StopReason : std::uint8_t {
  None,
  NoSetpoint,
  SetpointTimeout,
  NoPose,
  PoseStale,
  PoseUncertain,
  Bumper,
};

const char* toString(StopReason r);

class SafetyMonitor {
 public:
  explicit SafetyMonitor(const SafetyMonitorConfig& c = {}) : config_(c) {}
  void setpointReceived(double t) { last_setpoint_ = t; }
  // Variances of the fused pose (its covariance's diagonal).
  void poseReceived(double t, double var_x, double var_y, double var_theta);
  void bumper(bool pressed);
  // Clears a latched bumper stop once the bumper is released; false if still pressed.
  bool resetBumper();
  StopReason check(double now) const;

 private:
  SafetyMonitorConfig config_;
  double last_setpoint_ = -1.0, last_pose_ = -1.0;
  bool pose_uncertain_ = false, bumper_pressed_ = false, bumper_latched_ = false;
};

}  // namespace planner_quadtree
