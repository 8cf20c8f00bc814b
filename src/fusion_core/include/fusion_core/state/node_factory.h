#pragma once
// Fusion nodes for robots other than the thesis's, configured by the `robot` section of
// config/state_fusion.yaml: one node per logical sensor, in the configured state layout, with
// one of the general measurement models (planar pose or any subset of it, yaw, yaw rate, body
// velocity, GNSS position). The thesis's own three nodes are in experiments/thesis_nodes.h.

#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/local_enu_frame.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/state_fusion_config.h"

#include <memory>
#include <string>

namespace fusion_core {
namespace state {

struct MeasurementSpec {
  MeasurementKind kind = MeasurementKind::kPlanarPose;
  // kPlanarPose: PoseComponents bits (x, y, yaw); kBodyVelocity: VelocityComponents bits
  // (speed, yaw rate). z holds the selected components in that order.
  unsigned components = kPoseXYYaw;
  Eigen::Vector2d lever_arm = Eigen::Vector2d::Zero();  // GNSS antenna in base_link, m
};

// dim z of a spec (0 for an invalid component mask).
int measurementDim(const MeasurementSpec& spec);

// A node of layout config.robot.layout == kUnicycle (exchanges (x, y, theta); speed and yaw
// rate enter as control input via addControl) or kVelocity (exchanges (x, y, theta, v,
// omega)). Throws ConfigError for a model the layout cannot measure (yaw rate or body
// velocity in the unicycle layout: feed them as the control input) or a bad component mask.
std::unique_ptr<FusionNode<3>> makeUnicycleNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec);
std::unique_ptr<FusionNode<5>> makeVelocityNode(const StateFusionConfig& config,
                                                const std::string& name,
                                                const MeasurementSpec& spec);

// The control input of the unicycle layout from a body twist (nav_msgs/Odometry twist or
// cmd_vel): forward speed linear.x (m/s) and yaw rate angular.z (rad/s).
inline Control controlFromTwist(double linear_x, double angular_z) {
  return Control{linear_x, angular_z};
}

// A GNSS reading (sensor_msgs/NavSatFix: latitude, longitude, altitude and its ENU position
// covariance in m^2, row-major 3 x 3, or nullptr when unknown) as the reading of a
// kGnssPosition node: z = (east, north), R = the horizontal block. The frame takes its datum
// from the first valid fix unless it has one. False for an invalid fix or covariance.
bool gnssReading(LocalEnuFrame& frame, const GeodeticPoint& fix, const double* enu_covariance,
                 SensorReading& out);

}  // namespace state
}  // namespace fusion_core
