#pragma once
// Small conversions shared by the node's publishers.

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>

#include <cmath>
#include <string>

namespace robot_sim {
namespace ros_helpers {

// Simulated time (s) as a ROS stamp; /clock carries the same time, so stamps are exact.
inline ros::Time stamp(double t) { return ros::Time(std::max(0.0, t)); }

inline geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

inline geometry_msgs::TransformStamped transform(const std::string& parent,
                                                 const std::string& child, double x, double y,
                                                 double z, double yaw,
                                                 const ros::Time& stamp = ros::Time()) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.translation.z = z;
  t.transform.rotation = yawQuaternion(yaw);
  return t;
}

}  // namespace ros_helpers
}  // namespace robot_sim
