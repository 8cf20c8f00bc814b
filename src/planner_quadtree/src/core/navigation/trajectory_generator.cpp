#include "planner_quadtree/core/navigation/trajectory_generator.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {

std::string validateDifferentialDriveConfig(const DifferentialDriveConfig& c) {
  const double positive[] = {c.track, c.max_wheel_speed, c.max_yaw_rate, c.control_period,
                             c.rotate_in_place};
  for (double v : positive) {
    if (!(v > 0.0 && std::isfinite(v))) return "drive parameters must be positive numbers";
  }
  return {};
}

WheelSpeeds fromTwist(double v, double w, double track) {
  return {v - w * track / 2.0, v + w * track / 2.0, v, w};
}

WheelSpeeds fromWheels(double left, double right, double track) {
  return {left, right, (right + left) / 2.0, (right - left) / track};
}

Reference generateReference(const DifferentialDriveConfig& c, const Pose2& robot,
                            const Pose2& setpoint, double speed_limit) {
  const double dt = c.control_period;
  const Vec2 d = setpoint.position() - robot.position();
  const double distance = d.norm();
  Reference ref;
  ref.pose = robot;
  // At the setpoint: turn to its heading; else head for it along the straight line.
  const double line = distance > 1e-6 ? std::atan2(d.y(), d.x()) : setpoint.theta;
  const double error = wrapAngle(line - robot.theta);
  const double w = std::clamp(error / dt, -c.max_yaw_rate, c.max_yaw_rate);
  double v = 0.0;
  if (distance > 1e-6 && std::abs(error) <= c.rotate_in_place) {
    v = std::min({std::max(0.0, speed_limit), distance / dt, c.max_wheel_speed});
  }
  ref.pose.theta = wrapAngle(robot.theta + w * dt);
  ref.pose.x += v * dt * std::cos(line);
  ref.pose.y += v * dt * std::sin(line);
  ref.speeds = fromTwist(v, w, c.track);
  return ref;
}

}  // namespace planner_quadtree
