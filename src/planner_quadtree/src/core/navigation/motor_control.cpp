#include "planner_quadtree/core/navigation/motor_control.h"

namespace planner_quadtree {

void MotorControl::setSetpoint(double t, const Pose2& setpoint, double speed_limit) {
  monitor_.setpointReceived(t);
  setpoint_ = setpoint;
  speed_limit_ = speed_limit;
}

void MotorControl::setPose(double t, const Pose2& pose, double var_x, double var_y,
                           double var_theta) {
  monitor_.poseReceived(t, var_x, var_y, var_theta);
  pose_ = pose;
}

MotorCommand MotorControl::step(double now) {
  MotorCommand cmd;
  cmd.stop = monitor_.check(now);
  if (cmd.stop != StopReason::None) return cmd;
  cmd.reference = generateReference(config_.drive, pose_, setpoint_, speed_limit_);
  cmd.wheels = trackingControl(config_.gains, config_.drive, cmd.reference, pose_);
  return cmd;
}

}  // namespace planner_quadtree
