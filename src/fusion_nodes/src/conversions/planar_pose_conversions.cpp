#include "fusion_nodes/planar_pose_conversions.h"

#include <tf2/LinearMath/Quaternion.h>

#include <cmath>

namespace fusion_nodes {
namespace {
// Indices of x, y and yaw in the row-major 6x6 pose covariance.
constexpr int kPlanarIndex[3] = {0, 1, 5};
// Variance given to the states a planar estimate does not have (z, roll, pitch).
constexpr double kUnestimatedVariance = 1e6;
}  // namespace

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

fusion_core::state::PlanarEstimate toPlanarEstimate(const fusion_msgs::NodeEstimate& msg) {
  fusion_core::state::PlanarEstimate e;
  e.node = msg.node;
  e.stamp = msg.header.stamp.toSec();
  e.mean = Eigen::Vector3d(msg.pose.pose.position.x, msg.pose.pose.position.y,
                           yawOf(msg.pose.pose.orientation));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      e.covariance(r, c) = msg.pose.covariance[kPlanarIndex[r] * 6 + kPlanarIndex[c]];
    }
  }
  return e;
}

geometry_msgs::PoseWithCovariance toPoseWithCovariance(const Eigen::Vector3d& mean,
                                                       const Eigen::Matrix3d& covariance) {
  geometry_msgs::PoseWithCovariance p;
  p.pose.position.x = mean.x();
  p.pose.position.y = mean.y();
  p.pose.position.z = 0.0;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, mean.z());
  p.pose.orientation.x = q.x();
  p.pose.orientation.y = q.y();
  p.pose.orientation.z = q.z();
  p.pose.orientation.w = q.w();
  p.covariance.fill(0.0);
  for (int i : {2, 3, 4}) {
    p.covariance[i * 6 + i] = kUnestimatedVariance;
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      p.covariance[kPlanarIndex[r] * 6 + kPlanarIndex[c]] = covariance(r, c);
    }
  }
  return p;
}

}  // namespace fusion_nodes
