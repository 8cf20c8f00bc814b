#include "planner_quadtree/core/navigation/safety_monitor.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {

std::string validateSafetyMonitorConfig(const SafetyMonitorConfig& c) {
  if (!(c.setpoint_timeout > 0.0 && c.pose_timeout > 0.0 && c.max_position_std > 0.0 &&
        c.max_heading_std > 0.0)) {
    return "timeouts and uncertainty limits must be > 0";
  }
  return {};
}

const char* toString(StopReason r) {
  switch (r) {
    case StopReason::None:
      return "none";
    case StopReason::NoSetpoint:
      return "no setpoint yet";
    case StopReason::SetpointTimeout:
      return "setpoints stopped (watchdog)";
    case StopReason::NoPose:
      return "no pose yet";
    case StopReason::PoseStale:
      return "pose too old";
    case StopReason::PoseUncertain:
      return "pose too uncertain";
    case StopReason::Bumper:
      return "bumper";
  }
  return "unknown";
}

void SafetyMonitor::poseReceived(double t, double var_x, double var_y, double var_theta) {
  last_pose_ = t;
  const double position = std::max(var_x, var_y);
  // NaN variances count as uncertain: the comparisons below are false for them.
  pose_uncertain_ = !(position <= config_.max_position_std * config_.max_position_std &&
                      var_theta <= config_.max_heading_std * config_.max_heading_std);
}

void SafetyMonitor::bumper(bool pressed) {
  bumper_pressed_ = pressed;
  if (pressed) bumper_latched_ = true;
}

bool SafetyMonitor::resetBumper() {
  if (bumper_pressed_) return false;
  bumper_latched_ = false;
  return true;
}

StopReason SafetyMonitor::check(double now) const {
  if (bumper_latched_) return StopReason::Bumper;
  if (last_pose_ < 0.0) return StopReason::NoPose;
  if (!(now - last_pose_ <= config_.pose_timeout)) return StopReason::PoseStale;
  if (pose_uncertain_) return StopReason::PoseUncertain;
  if (last_setpoint_ < 0.0) return StopReason::NoSetpoint;
  if (!(now - last_setpoint_ <= config_.setpoint_timeout)) return StopReason::SetpointTimeout;
  return StopReason::None;
}

}  // namespace planner_quadtree
