#pragma once
// The navigator (thesis 5.3.4): follows the planner's path and gives motor control its
// setpoint, a look-ahead point at a speed-dependent distance along the path (5.3.3.2); it
// slows down and stops before an obstacle on the path (6.2.2.1), brings the robot back when it
// leaves the manoeuvre corridor (deviation correction), and asks for a new local map and path
// when the robot leaves the safety circle.

#include "planner_quadtree/core/navigation/path_geometry.h"
#include "planner_quadtree/core/navigation/safety_zones.h"

#include <cstdint>
#include <string>
#include <vector>

namespace planner_quadtree {

struct NavigatorConfig {
  double max_speed = 0.1;          // m/s, the thesis robot's top speed (6.3.3.2)
  double lookahead_min = 0.3;      // m, setpoint distance at rest
  double lookahead_time = 3.0;     // s, plus speed times this
  double deceleration = 0.05;      // m/s^2, braking used for the slow-down profile
  double stop_distance = 0.2;      // m, stop this far before an obstacle on the path
  double deviation_margin = 0.15;  // m, off the path beyond this: correct (the corridor)
  double correction_speed = 0.5;   // fraction of max_speed while correcting
  double goal_tolerance = 0.1;     // m
};

std::string validateNavigatorConfig(const NavigatorConfig& c);

enum class NavigationMode : std::uint8_t {
  NoPath,
  Following,
  Correcting,   // off the corridor: setpoint back on the path
  SlowingDown,  // an obstacle ahead on the path
  Stopped,      // an obstacle within the stopping distance
  GoalReached,
};

const char* toString(NavigationMode m);

struct NavigatorCommand {
  NavigationMode mode = NavigationMode::NoPath;
  Pose2 setpoint;                    // the pose motor control heads for
  double speed_limit = 0.0;          // m/s
  double obstacle_distance = 0.0;    // m along the path (infinity: none seen)
  bool leave_safety_circle = false;  // ask for a new local map and path
};

class Navigator {
 public:
  explicit Navigator(const NavigatorConfig& config = {}, const SafetyZonesConfig& zones = {})
      : config_(config), zones_(zones) {}
  // obstacle_distance: m along the path from the robot to the first obstacle in the
  // corridor (obstacleDistanceAlong), infinity if none.
  NavigatorCommand step(const Pose2& pose, double speed, const std::vector<Vec2>& path,
                        double obstacle_distance);
  // A new local map and path: the safety circle is centred on the robot again.
  void newLocalMap(const Vec2& robot) { zones_.recentre(robot); }
  const SafetyZones& zones() const { return zones_; }

 private:
  NavigatorConfig config_;
  SafetyZones zones_;
};

}  // namespace planner_quadtree
