#pragma once
// Builds one state-fusion node (a LocalFilterNode) from a run-time description: its exchanged
// layout, its measurement model, its noise and its initial state. This is the one place that
// maps names from configuration onto the filter's compile-time types; the ROS nodelets
// (fusion_nodes) and the robot section of config/state_fusion.yaml both build their nodes
// here. The thesis's three experiment nodes are in experiments/thesis_nodes.h.
//
// Exchanged layouts and the models each can measure:
//   thesis_shared (K = 6, appendix D variant A): every model but yaw rate and body velocity;
//   common (K = 3, variant B and the unicycle with a control input): the same, each node in
//     its own layout (compass + theta_c, odometer + x_e, y_e, the others (x, y, theta));
//   velocity (K = 5, (x, y, theta, v, omega)): every model but compass and odometer.

#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/local_enu_frame.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/state_fusion_config.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fusion_core {
namespace state {

struct MeasurementSpec {
  MeasurementSpec() = default;
  MeasurementSpec(MeasurementKind kind_, unsigned components_ = 0u,
                  const Eigen::Vector2d& lever_arm_ = Eigen::Vector2d::Zero())
      : kind(kind_), components(components_), lever_arm(lever_arm_) {}

  MeasurementKind kind = MeasurementKind::kPlanarPose;
  // kPlanarPose: PoseComponents bits (x, y, yaw); kBodyVelocity: VelocityComponents bits
  // (speed, yaw rate). z holds the selected components in that order.
  unsigned components = kPoseXYYaw;
  Eigen::Vector2d lever_arm = Eigen::Vector2d::Zero();  // GNSS antenna in base_link, m
  BeaconGeometry beacons;                               // kBeaconRanges
};

// The model names of the configuration: compass, yaw, position (x, y), pose (x, y, yaw),
// odometer, beacon_ranges, yaw_rate, speed, body_velocity (speed and yaw rate), gnss.
// Throws ConfigError listing them.
MeasurementSpec parseMeasurementModel(const std::string& name);
std::string measurementModelName(const MeasurementSpec& spec);
// dim z of a spec (0 for an invalid component mask).
int measurementDim(const MeasurementSpec& spec);

// "thesis_shared", "common" (also "unicycle") or "velocity"; throws ConfigError.
LayoutId parseExchangedLayout(const std::string& name);
// K of an exchanged layout (6, 3, 5), 0 for a layout that is not exchanged.
int exchangedDim(LayoutId layout);

struct NodeSpec {
  std::string name;  // the node's logical sensor, the contributions' sender
  LayoutId layout = LayoutId::kThesisShared;  // exchanged layout
  MeasurementSpec measurement;
  ProcessModelParameters process;
  NodeOptions options;
  std::map<std::string, double> process_noise;  // W by state name; absent states: 0
  std::vector<double> variance;                 // the fixed R's diagonal, measurementDim values
  CovariancePolicy covariance;                  // fixed R or the reading's own, override, floor
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();                     // x, y, theta
  Eigen::Matrix3d initial_covariance = Eigen::Matrix3d::Identity() * 1000.0;  // of the pose
  std::map<std::string, double> initial_variance;  // P(0) of the other states by name
  double default_variance = 1000.0;                // P(0) of the states not named there
};

// Throws ConfigError naming what is wrong (R size, non-positive variance, a model the layout
// cannot measure, a bad component mask, a non-finite initial state).
void checkNodeSpec(const NodeSpec& spec);

// K must be exchangedDim(spec.layout); throws ConfigError (checkNodeSpec).
template <int K>
std::unique_ptr<FusionNode<K>> makeNode(const NodeSpec& spec);
template <>
std::unique_ptr<FusionNode<3>> makeNode<3>(const NodeSpec& spec);
template <>
std::unique_ptr<FusionNode<5>> makeNode<5>(const NodeSpec& spec);
template <>
std::unique_ptr<FusionNode<6>> makeNode<6>(const NodeSpec& spec);

// A node of the `robot` section of state_fusion.yaml: layout config.robot.layout == kUnicycle
// (exchanges (x, y, theta); speed and yaw rate enter as control input via addControl) or
// kVelocity (exchanges (x, y, theta, v, omega)), the section's noise for its model.
NodeSpec robotNodeSpec(const StateFusionConfig& config, const std::string& name,
                       const MeasurementSpec& measurement);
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
