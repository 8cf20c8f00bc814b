#pragma once
// Trajectory generation for the differential drive (thesis 5.3.2.1): the reference is the
// straight line from the robot to the setpoint, sampled at the control period, with rotation
// in place when the heading error is large (a C0 reference suffices: the curvature may be
// unbounded when v = 0, eq. 5.2). Kinematics, eq. 5.1: v = (V_r + V_l) / 2, w = (V_r - V_l) / d.

#include "planner_quadtree/core/navigation/path_geometry.h"

#include <string>

namespace planner_quadtree {

struct DifferentialDriveConfig {
  double track = 0.5;            // m, d of eq. 5.1 (robot_driver's robot.yaml)
  double max_wheel_speed = 0.2;  // m/s, each wheel
  double max_yaw_rate = 0.5;     // rad/s
  double control_period = 0.5;   // s, the thesis's motor-control period (6.3.1)
  double rotate_in_place = 0.5;  // rad, heading error above which the robot turns on the spot
};

std::string validateDifferentialDriveConfig(const DifferentialDriveConfig& c);

struct WheelSpeeds {
  double left = 0.0, right = 0.0;  // m/s
  double v = 0.0, w = 0.0;         // m/s, rad/s
};

WheelSpeeds fromTwist(double v, double w, double track);
WheelSpeeds fromWheels(double left, double right, double track);

struct Reference {
  Pose2 pose;          // where the robot should be one control period from now
  WheelSpeeds speeds;  // the wheel speeds that take it there (feed-forward)
};

Reference generateReference(const DifferentialDriveConfig& c, const Pose2& robot,
                            const Pose2& setpoint, double speed_limit);

}  // namespace planner_quadtree
