#pragma once
// A planar pose (x, y, yaw) in metres and radians.

#include <Eigen/Core>

#include "robot_sim/common/angles.h"

namespace robot_sim {

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }

  // This pose composed with a pose (or point) expressed in its frame.
  Pose2 compose(const Pose2& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y,
            wrapAngle(yaw + local.yaw)};
  }
  Eigen::Vector2d transform(const Eigen::Vector2d& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }
};

}  // namespace robot_sim
