#pragma once
// The part of a state-fusion node (thesis 3.3.2, Fig. 3-2) that does not talk to ROS: its
// logical sensor (a pluginlib plugin), its filter and the cycle own reading -> observe ->
// contribution out, peer contribution -> receive, listen-window cycle -> assimilate ->
// estimate, with the node's counts. Driven by the live node (StateFusionNode: subscriptions,
// publishers, timers, services, diagnostics) and by the offline bag tool
// (fusion_state_offline), which gives it their inputs, clock, tf and contribution output.

#include <fusion_msgs/InformationContribution.h>
#include <fusion_msgs/NodeAccounting.h>
#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <fusion_msgs/SensorCommand.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <tf2_ros/buffer.h>

#include <functional>
#include <memory>
#include <optional>
#include <pluginlib/class_loader.hpp>
#include <string>

#include "fusion_nodes/state/logical_sensor.h"
#include "fusion_nodes/state/param_source.h"
#include "fusion_nodes/state/state_filter.h"
#include "state_node_params.h"

namespace fusion_nodes {

class StateFusionCore : public SensorHost {
 public:
  // Counts of what never reached the filter, and of the contributions this node sent.
  struct Counts {
    std::uint64_t sent = 0;
    std::uint64_t own_outcomes[5] = {};  // by fusion_core::state::ObservationOutcome
    std::uint64_t wrong_layout = 0, malformed = 0, future = 0, overflow = 0;
    std::uint64_t dropped_link_in = 0, dropped_link_out = 0, dropped_removed = 0;
    std::uint64_t controls = 0, bad_controls = 0;
    std::uint64_t pose_resets = 0, filter_resets = 0;
    std::uint64_t cycles = 0;
  };

  // What the driver gives the node.
  struct Environment {
    SensorInputs* inputs = nullptr;  // where the sensor and the control input register topics
    tf2_ros::Buffer* tf = nullptr;
    std::function<double()> clock;  // s
    // A validated own contribution to broadcast to the peers.
    std::function<void(const fusion_msgs::InformationContribution&)> send;
  };

  // name: the logical sensor's name (the contributions' sender); params from
  // readStateNodeParams(pnh, name); pnh: the node's parameters (the sensor reads pnh's
  // `sensor` namespace). Throws std::runtime_error for a bad parameter or an unknown plugin.
  StateFusionCore(const std::string& name, StateNodeParams params, const ParamSource& pnh,
                  Environment env);
  ~StateFusionCore() override;

  // SensorHost
  void offer(const StateReading& reading) override;
  tf2_ros::Buffer& tfBuffer() override { return *env_.tf; }
  Eigen::Vector3d currentPose() const override { return filter_->estimate().mean; }
  double now() const override { return env_.clock(); }

  // A peer's contribution (own ones are skipped by sender name).
  void receive(const fusion_msgs::InformationContribution& msg);
  // The listen-window cycle: assimilates the queued contributions; the estimate predicted to
  // now, nothing while the sensor is eliminated.
  std::optional<fusion_msgs::NodeEstimate> cycle();

  // Set pose (rviz initialpose); false (logged) for another frame or a bad pose.
  bool setPose(const geometry_msgs::PoseWithCovarianceStamped& msg);
  // Restart from the initial state.
  void reset();
  // The simulator's link cuts (sim/faults) of this node's link.
  void setLinks(bool incoming_up, bool outgoing_up) {
    incoming_up_ = incoming_up;
    outgoing_up_ = outgoing_up;
  }
  // A SensorCommand request; fills res.
  void command(const fusion_msgs::SensorCommand::Request& req,
               fusion_msgs::SensorCommand::Response& res);

  fusion_msgs::NodeAccounting accounting(const ros::Time& now) const;
  // STATUS_* of fusion_msgs/NodeEstimate at `now`.
  std::uint8_t nodeStatus(double now, bool healthy) const;

  const std::string& name() const { return name_; }
  const StateNodeParams& params() const { return params_; }
  const LogicalSensor& sensor() const { return *sensor_; }
  const StateFilter& filter() const { return *filter_; }
  const Counts& counts() const { return counts_; }

 private:
  void buildFilter(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance, double stamp);
  void registerControl();
  void startClockIfNeeded(double stamp);
  void addControl(double stamp, const std::optional<fusion_core::state::Control>& u);

  std::string name_;
  StateNodeParams params_;
  Environment env_;
  pluginlib::ClassLoader<LogicalSensor> loader_;
  pluginlib::UniquePtr<LogicalSensor> sensor_;
  std::unique_ptr<StateFilter> filter_;
  Counts counts_;
  bool incoming_up_ = true, outgoing_up_ = true;
  double last_peer_ = -1e300;  // s, stamp of the last queued peer contribution (receive time)
  double last_own_ = -1e300;   // s, receive time of the last own reading
};

}  // namespace fusion_nodes
