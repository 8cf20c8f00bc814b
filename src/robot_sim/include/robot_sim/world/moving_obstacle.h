#pragma once
// An obstacle that moves along a scripted path at constant speed: people, carts, doors. Its
// shape is a circle or a box whose length lies along the direction of travel.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot_sim/common/pose2.h"

namespace robot_sim {

struct MovingObstacleSpec {
  enum class Shape { kCircle, kBox };
  enum class Mode { kLoop, kPingPong, kOnce };

  std::string name;
  Shape shape = Shape::kCircle;
  double radius = 0.25;  // m, circle
  double length = 0.5;   // m, box, along the direction of travel
  double width = 0.5;    // m, box
  double height = 1.7;   // m, for the camera
  double speed = 0.5;    // m/s along the path
  Mode mode = Mode::kPingPong;
  double start_time = 0.0;  // s; before it the obstacle waits at the first point
  std::vector<Eigen::Vector2d> path;
};

class MovingObstacle {
 public:
  // Throws std::invalid_argument for an empty path, a negative speed or a bad size.
  explicit MovingObstacle(MovingObstacleSpec spec);

  const MovingObstacleSpec& spec() const { return spec_; }
  // Pose at time t (yaw along the current segment).
  Pose2 poseAt(double t) const;
  // Speed vector at time t (m/s).
  Eigen::Vector2d velocityAt(double t) const;
  bool contains(const Pose2& pose, const Eigen::Vector2d& p) const;
  // Outline of the box at a pose (4 corners), or of the circle's bounding square.
  std::vector<Eigen::Vector2d> outline(const Pose2& pose) const;
  // Unit outward normal of the surface nearest to p; zero vector near a box corner (diffuse).
  Eigen::Vector2d surfaceNormal(const Pose2& pose, const Eigen::Vector2d& p) const;

 private:
  // Distance travelled along the (unfolded) path at time t, and the direction sign.
  double arcLength(double t, double& direction) const;
  Eigen::Vector2d pointAt(double s, Eigen::Vector2d& tangent) const;

  MovingObstacleSpec spec_;
  std::vector<double> cumulative_;  // path length at each vertex (closed for loops)
  double total_ = 0.0;
};

}  // namespace robot_sim
