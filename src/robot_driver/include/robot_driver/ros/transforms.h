#pragma once
// Planar poses as ROS messages, for the driver's ROS adapter and robot_sim's direct mode
// (which publishes the driver's topics itself): one home for both. Header-only; needs
// geometry_msgs (a dependency robot_driver exports), not the ROS-free robot_driver_core.

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>

#include <array>
#include <boost/array.hpp>
#include <cmath>
#include <string>

namespace robot_driver {
namespace ros_adapter {

// A rotation of `yaw` rad about z (REP-103: counter-clockwise seen from above).
inline geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

// The transform of `child` in `parent`: a translation and a yaw.
inline geometry_msgs::TransformStamped planarTransform(const std::string& parent,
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

// 6x6 pose covariance (x, y, z, roll, pitch, yaw) with the planar (x, y, yaw) block from a
// row-major 3x3 one and `unobserved` on the diagonal of z, roll and pitch.
inline void planarCovariance(const std::array<double, 9>& c, double unobserved,
                             boost::array<double, 36>& out) {
  out.fill(0.0);
  const int index[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[6 * index[i] + index[j]] = c[3 * i + j];
  out[14] = out[21] = out[28] = unobserved;
}

}  // namespace ros_adapter
}  // namespace robot_driver
