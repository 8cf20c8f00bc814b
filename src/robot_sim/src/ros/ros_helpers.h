#pragma once
// Small conversions shared by the node's publishers. Planar poses as messages come from the
// driver's robot_driver/ros/transforms.h: direct mode publishes the driver's topics, so it
// converts as the driver does.

#include <ros/time.h>

#include <algorithm>

#include "robot_driver/ros/transforms.h"

namespace robot_sim {
namespace ros_helpers {

using robot_driver::ros_adapter::planarCovariance;
using robot_driver::ros_adapter::planarTransform;
using robot_driver::ros_adapter::yawQuaternion;

// Simulated time (s) as a ROS stamp; /clock carries the same time, so stamps are exact.
inline ros::Time stamp(double t) { return ros::Time(std::max(0.0, t)); }

}  // namespace ros_helpers
}  // namespace robot_sim
