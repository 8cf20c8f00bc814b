#include "planner_quadtree/core/navigation/navigator.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {

std::string validateNavigatorConfig(const NavigatorConfig& c) {
  const double positive[] = {c.max_speed, c.lookahead_min, c.deceleration, c.goal_tolerance,
                             c.correction_speed};
  for (double v : positive) {
    if (!(v > 0.0 && std::isfinite(v))) return "navigator speeds, distances and rates must be > 0";
  }
  if (!(c.lookahead_time >= 0.0 && c.stop_distance >= 0.0 && c.deviation_margin > 0.0)) {
    return "lookahead_time and stop_distance must be >= 0, deviation_margin > 0";
  }
  if (c.correction_speed > 1.0) return "correction_speed is a fraction of max_speed (<= 1)";
  return {};
}

const char* toString(NavigationMode m) {
  switch (m) {
    case NavigationMode::NoPath:
      return "no path";
    case NavigationMode::Following:
      return "following";
    case NavigationMode::Correcting:
      return "correcting";
    case NavigationMode::SlowingDown:
      return "slowing down";
    case NavigationMode::Stopped:
      return "stopped before an obstacle";
    case NavigationMode::GoalReached:
      return "goal reached";
  }
  return "unknown";
}

NavigatorCommand Navigator::step(const Pose2& pose, double speed, const std::vector<Vec2>& path,
                                 double obstacle_distance) {
  NavigatorCommand cmd;
  cmd.setpoint = pose;
  cmd.obstacle_distance = obstacle_distance;
  if (path.empty()) return cmd;
  const Vec2 p = pose.position();
  cmd.leave_safety_circle = !zones_.insideCircle(p);
  if ((p - path.back()).norm() <= config_.goal_tolerance) {
    cmd.mode = NavigationMode::GoalReached;
    return cmd;
  }
  const PathProjection at = project(path, p);
  // Look-ahead grows with speed so that there is time to react (5.3.3.2).
  const double lookahead = config_.lookahead_min + std::max(0.0, speed) * config_.lookahead_time;
  double heading = pose.theta;
  cmd.mode = NavigationMode::Following;
  cmd.speed_limit = config_.max_speed;
  double target = at.along + lookahead;
  if (at.distance > config_.deviation_margin) {
    // Back to the path: the setpoint is the closest path point a little ahead.
    cmd.mode = NavigationMode::Correcting;
    target = at.along + config_.lookahead_min;
    cmd.speed_limit = config_.max_speed * config_.correction_speed;
  }
  const Vec2 sp = pointAlong(path, target, &heading);
  cmd.setpoint = {sp.x(), sp.y(), heading};
  // Slow down to stop `stop_distance` before an obstacle: v = sqrt(2 a d).
  const double room = obstacle_distance - config_.stop_distance;
  if (room <= 0.0) {
    cmd.mode = NavigationMode::Stopped;
    cmd.speed_limit = 0.0;
    cmd.setpoint = pose;
  } else if (std::isfinite(room)) {
    const double braking = std::sqrt(2.0 * config_.deceleration * room);
    if (braking < cmd.speed_limit) {
      cmd.speed_limit = braking;
      if (cmd.mode == NavigationMode::Following) cmd.mode = NavigationMode::SlowingDown;
    }
  }
  return cmd;
}

}  // namespace planner_quadtree
