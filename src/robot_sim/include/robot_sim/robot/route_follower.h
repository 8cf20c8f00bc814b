#pragma once
// A scripted mission before the planner exists: drives through the world's route waypoints
// with a simple heading controller, from the true pose. It turns in place when the next
// waypoint lies far off its heading (the thesis's reference curve may be merely C0, 5.3.2.1),
// slows down before a stop, and waits where a waypoint says so.

#include <cstddef>

#include "robot_sim/common/pose2.h"
#include "robot_sim/world/world_description.h"

namespace robot_sim {

struct RouteFollowerParameters {
  double control_period = 0.1;       // s (the thesis's real robot: 0.5 s)
  double arrival_tolerance = 0.15;   // m
  double turn_in_place_angle = 0.6;  // rad: a larger heading error stops and turns first
  double heading_gain = 2.0;         // rad/s per rad of heading error
  double max_yaw_rate = 1.5;         // rad/s
  double slow_down_distance = 0.6;   // m before a stop
  double min_speed = 0.08;           // m/s while approaching a stop
};

class RouteFollower {
 public:
  RouteFollower(Route route, const RouteFollowerParameters& parameters, double track,
                double max_wheel_speed);

  // Wheel speeds (m/s) for the robot at `pose` at time t.
  void control(double t, const Pose2& pose, double& left, double& right);
  bool finished() const { return finished_; }
  std::size_t currentWaypoint() const { return index_; }
  std::size_t laps() const { return laps_; }

 private:
  Route route_;
  RouteFollowerParameters parameters_;
  double track_, max_wheel_speed_;
  std::size_t index_ = 0;
  std::size_t laps_ = 0;
  bool waiting_ = false;
  double wait_until_ = 0.0;
  bool finished_ = false;
};

}  // namespace robot_sim
