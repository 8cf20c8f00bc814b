#pragma once
// Motor control (thesis 5.3.2, actor ControlMotores): each control period it turns the
// latest setpoint into a reference (trajectory generation) and the reference into wheel
// speeds (trajectory control), unless the safety monitor says stop.

#include "planner_quadtree/core/navigation/safety_monitor.h"
#include "planner_quadtree/core/navigation/tracking_controller.h"
#include "planner_quadtree/core/navigation/trajectory_generator.h"

namespace planner_quadtree {

struct MotorControlConfig {
  DifferentialDriveConfig drive;
  TrackingGains gains;
  SafetyMonitorConfig safety;
};

struct MotorCommand {
  WheelSpeeds wheels;  // zero when stopped
  StopReason stop = StopReason::None;
  Reference reference;
};

class MotorControl {
 public:
  explicit MotorControl(const MotorControlConfig& c = {}) : config_(c), monitor_(c.safety) {}
  void setSetpoint(double t, const Pose2& setpoint, double speed_limit);
  void setPose(double t, const Pose2& pose, double var_x, double var_y, double var_theta);
  void setBumper(bool pressed) { monitor_.bumper(pressed); }
  bool resetBumper() { return monitor_.resetBumper(); }
  MotorCommand step(double now);

 private:
  MotorControlConfig config_;
  SafetyMonitor monitor_;
  Pose2 setpoint_, pose_;
  double speed_limit_ = 0.0;
};

}  // namespace planner_quadtree
