#pragma once
// One state-fusion node per state logical sensor (thesis 3.3.2, Fig. 3-2, Ch. 5), with no
// fusion centre: it loads its logical sensor (pluginlib), runs a fusion_core local filter on
// its readings, broadcasts the validated information contributions to its peers on
// `contributions`, validates and assimilates theirs every cycle (listen window), and publishes
// its full-state estimate on `estimates` (fusion_msgs/NodeEstimate), its accounting on
// `accounting` and ~accounting, its life cycle on `sensor_status` and /diagnostics.
// Inputs: the control topic (every node predicts with it), `initialpose` (set pose), `reset`,
// sim/faults (a cut link drops what it would receive or send), ~command (SensorCommand).
// Used by the fusion_nodes/StateFusion nodelet and the state_fusion_node executable.

#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_msgs/FaultState.h>
#include <fusion_msgs/GetAccounting.h>
#include <fusion_msgs/InformationContribution.h>
#include <fusion_msgs/NodeAccounting.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <fusion_msgs/SensorCommand.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <memory>
#include <optional>
#include <pluginlib/class_loader.hpp>

#include "fusion_nodes/state/logical_sensor.h"
#include "fusion_nodes/state/state_filter.h"
#include "state_node_params.h"

namespace fusion_nodes {

class StateFusionNode : public SensorHost {
 public:
  // name: the node's name; its last component is the logical sensor's name. Throws
  // std::runtime_error for a bad parameter or an unknown sensor plugin.
  StateFusionNode(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~StateFusionNode() override;

  // SensorHost
  void offer(const StateReading& reading) override;
  tf2_ros::Buffer& tfBuffer() override { return *tf_buffer_; }
  Eigen::Vector3d currentPose() const override { return filter_->estimate().mean; }

 private:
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

  void buildFilter(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance, double stamp);
  void subscribeControl(ros::NodeHandle& nh);
  void startClockIfNeeded(double stamp);
  void addControl(double stamp, const std::optional<fusion_core::state::Control>& u);
  void onIncrementControl(const fusion_msgs::OdometryIncrement::ConstPtr& m);
  void onTwistControl(const geometry_msgs::Twist::ConstPtr& m);
  void onOdometryControl(const nav_msgs::Odometry::ConstPtr& m);
  void onContribution(const fusion_msgs::InformationContribution::ConstPtr& msg);
  void onCycle(const ros::TimerEvent&);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void onFaults(const fusion_msgs::FaultState::ConstPtr& msg);
  bool onCommand(fusion_msgs::SensorCommand::Request& req,
                 fusion_msgs::SensorCommand::Response& res);
  bool onAccounting(fusion_msgs::GetAccounting::Request&,
                    fusion_msgs::GetAccounting::Response& res);
  fusion_msgs::NodeAccounting accounting(const ros::Time& now) const;
  void publishEstimate(const ros::Time& now);
  void publishStatus();
  std::uint8_t nodeStatus(const ros::Time& now, bool healthy) const;
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string name_;
  StateNodeParams params_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  pluginlib::ClassLoader<LogicalSensor> loader_;
  pluginlib::UniquePtr<LogicalSensor> sensor_;
  std::unique_ptr<StateFilter> filter_;
  Counts counts_;
  bool incoming_up_ = true, outgoing_up_ = true;
  double last_peer_ = -1e300;  // s, stamp of the last queued peer contribution (receive time)
  double last_own_ = -1e300;   // s, receive time of the last own reading
  std::uint8_t published_lifecycle_ = 255;
  ros::Time last_report_;
  std::uint64_t last_delivered_ = 0, last_sent_ = 0;

  ros::Publisher contribution_pub_, estimate_pub_, accounting_pub_, status_pub_;
  ros::Subscriber contribution_sub_, control_sub_, initial_pose_sub_, reset_sub_, faults_sub_;
  ros::ServiceServer command_srv_, accounting_srv_;
  ros::Timer cycle_timer_, diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace fusion_nodes
