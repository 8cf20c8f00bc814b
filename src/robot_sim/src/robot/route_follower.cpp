#include "robot_sim/robot/route_follower.h"

#include <algorithm>
#include <cmath>

#include "robot_sim/robot/diff_drive.h"

namespace robot_sim {

RouteFollower::RouteFollower(Route route, const RouteFollowerParameters& parameters, double track,
                             double max_wheel_speed)
    : route_(std::move(route)),
      parameters_(parameters),
      track_(track),
      max_wheel_speed_(max_wheel_speed) {
  finished_ = route_.waypoints.empty();
}

void RouteFollower::control(double t, const Pose2& pose, double& left, double& right) {
  left = right = 0.0;
  if (finished_) return;
  if (waiting_) {
    if (t < wait_until_) return;
    waiting_ = false;
    if (++index_ >= route_.waypoints.size()) {
      ++laps_;
      index_ = 0;
      if (!route_.loop) {
        finished_ = true;
        return;
      }
    }
  }
  const RouteWaypoint& target = route_.waypoints[index_];
  const Eigen::Vector2d to = target.position - pose.position();
  const double distance = to.norm();
  const bool last = index_ + 1 == route_.waypoints.size() && !route_.loop;
  if (distance < parameters_.arrival_tolerance) {
    waiting_ = true;
    wait_until_ = t + target.wait;
    return;
  }
  const double error = wrapAngle(std::atan2(to.y(), to.x()) - pose.yaw);
  const double w = std::clamp(parameters_.heading_gain * error, -parameters_.max_yaw_rate,
                              parameters_.max_yaw_rate);
  double v = 0.0;
  if (std::abs(error) < parameters_.turn_in_place_angle) {
    v = target.speed * std::cos(error);
    if (last || target.wait > 0.0)
      v = std::min(v, std::max(parameters_.min_speed,
                               target.speed * distance / parameters_.slow_down_distance));
  }
  wheelSpeedsFor(v, w, track_, max_wheel_speed_, left, right);
}

}  // namespace robot_sim
