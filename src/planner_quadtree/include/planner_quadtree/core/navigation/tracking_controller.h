#pragma once
// Trajectory control (thesis 5.3.2.2, Figs. 5-21, 5-22): proportional corrections of the
// reference wheel speeds by the trajectory errors,
//   e_g   = theta_ref - theta                                   (5.5, heading)
//   e_tan =  (x_ref - x) cos theta_ref + (y_ref - y) sin theta_ref  (5.6, along-track)
//   e_nor = -(x_ref - x) sin theta_ref + (y_ref - y) cos theta_ref  (5.7, cross-track)
//   V_l = V_l,ref + k_t e_tan - k_n e_nor - k_g e_g                 (5.3)
//   V_r = V_r,ref + k_t e_tan + k_n e_nor + k_g e_g                 (5.4)
// (e_nor > 0: the reference is on the robot's left, so the right wheel speeds up.) The thesis
// gives no gains; ours are in config/planner.yaml.

#include "planner_quadtree/core/navigation/trajectory_generator.h"

#include <string>

namespace planner_quadtree {

struct TrackingGains {
  double k_tangential = 0.4;  // (m/s)/m, along-track error
  double k_normal = 0.6;      // (m/s)/m, cross-track error
  double k_heading = 0.1;     // (m/s)/rad, heading error
};

std::string validateTrackingGains(const TrackingGains& g);

struct TrackingErrors {
  double heading = 0.0, along = 0.0, cross = 0.0;  // rad, m, m
};

TrackingErrors trackingErrors(const Pose2& reference, const Pose2& robot);

// Wheel speeds (saturated at max_wheel_speed, keeping their ratio) and the twist they give.
WheelSpeeds trackingControl(const TrackingGains& gains, const DifferentialDriveConfig& drive,
                            const Reference& reference, const Pose2& robot);

}  // namespace planner_quadtree
