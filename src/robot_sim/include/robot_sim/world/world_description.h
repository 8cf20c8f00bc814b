#pragma once
// A world folder (src/robot_sim/worlds/<name>/, docs/INTERFACES.md): world.yaml with the
// start pose, the moving obstacles, the magnetic environment and the scripted route; the true
// map and the a-priori map in map_server format; beacons.yaml with the fixed emitters.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot_sim/common/pose2.h"
#include "robot_sim/grid/occupancy_grid.h"
#include "robot_sim/world/magnetic_field.h"
#include "robot_sim/world/moving_obstacle.h"

namespace robot_sim {

struct BeaconEmitter {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, in the map frame
};

struct RouteWaypoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double speed = 0.5;  // m/s on the leg towards this waypoint
  double wait = 0.0;   // s to stay once there
};

struct Route {
  bool loop = false;
  std::vector<RouteWaypoint> waypoints;
};

struct WorldDescription {
  std::string name;
  std::string folder;
  std::string description;
  OccupancyGrid truth;  // walls and every static obstacle
  OccupancyGrid prior;  // the a-priori map given to the robot
  std::string map_yaml, prior_yaml;
  std::vector<BeaconEmitter> emitters;
  Pose2 start;
  double wall_height = 2.5;
  std::vector<MovingObstacleSpec> moving_obstacles;
  MagneticField magnetic;
  Route route;
};

// Loads a world from its folder (or from its world.yaml). Throws std::runtime_error naming
// the file and key of any problem, including a start pose inside an obstacle.
WorldDescription loadWorld(const std::string& folder_or_file);

std::vector<BeaconEmitter> loadBeacons(const std::string& path);

}  // namespace robot_sim
