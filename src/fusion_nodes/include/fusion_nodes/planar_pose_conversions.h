#pragma once
// Conversions between the fusion messages and fusion_core's planar estimates. The planar
// state (x, y, yaw) travels as a 3-D pose with z = 0 and the standard 6x6 covariance layout
// (x, y, z, roll, pitch, yaw), of which the (x, y, yaw) block is used.

#include <fusion_core/state/best_estimate_selector.h>
#include <fusion_msgs/NodeEstimate.h>
#include <geometry_msgs/PoseWithCovariance.h>

namespace fusion_nodes {

// Yaw of a quaternion, in (-pi, pi].
double yawOf(const geometry_msgs::Quaternion& q);

fusion_core::state::PlanarEstimate toPlanarEstimate(const fusion_msgs::NodeEstimate& msg);

// z, roll and pitch get a large variance: they are not estimated, which rviz and
// robot_localization read correctly.
geometry_msgs::PoseWithCovariance toPoseWithCovariance(const Eigen::Vector3d& mean,
                                                       const Eigen::Matrix3d& covariance);

}  // namespace fusion_nodes
