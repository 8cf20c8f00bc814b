#pragma once
// One state-fusion node per state logical sensor (thesis 3.3.2, Fig. 3-2, Ch. 5), with no
// fusion centre: it loads its logical sensor (pluginlib), runs a fusion_core local filter on
// its readings, broadcasts the validated information contributions to its peers on
// `contributions`, validates and assimilates theirs every cycle (listen window), and publishes
// its full-state estimate on `estimates` (fusion_msgs/NodeEstimate), its accounting on
// `accounting` and ~accounting, its life cycle on `sensor_status` and /diagnostics.
// Inputs: the control topic (every node predicts with it), `initialpose` (set pose), `reset`,
// sim/faults (a cut link drops what it would receive or send), ~command (SensorCommand).
// The fusion itself is StateFusionCore (shared with the offline bag tool); this class is its
// ROS shell. Used by the fusion_nodes/StateFusion nodelet and the state_fusion_node executable.

#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_msgs/FaultState.h>
#include <fusion_msgs/GetAccounting.h>
#include <fusion_msgs/InformationContribution.h>
#include <fusion_msgs/SensorCommand.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <vector>

#include "state_fusion_core.h"

namespace fusion_nodes {

class StateFusionNode : public SensorInputs {
 public:
  // name: the node's name; its last component is the logical sensor's name. Throws
  // std::runtime_error for a bad parameter or an unknown sensor plugin.
  StateFusionNode(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~StateFusionNode() override;

  // SensorInputs: subscribed once the node is built.
  std::string resolve(const std::string& topic) const override { return robotTopic(nh_, topic); }
  void add(TopicInput input) override { inputs_.push_back(std::move(input)); }

 private:
  void onContribution(const fusion_msgs::InformationContribution::ConstPtr& msg);
  void onCycle(const ros::TimerEvent&);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void onFaults(const fusion_msgs::FaultState::ConstPtr& msg);
  bool onCommand(fusion_msgs::SensorCommand::Request& req,
                 fusion_msgs::SensorCommand::Response& res);
  bool onAccounting(fusion_msgs::GetAccounting::Request&,
                    fusion_msgs::GetAccounting::Response& res);
  void publishStatus();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  std::string name_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<TopicInput> inputs_;
  std::unique_ptr<StateFusionCore> core_;
  std::uint8_t published_lifecycle_ = 255;
  ros::Time last_report_;
  std::uint64_t last_delivered_ = 0, last_sent_ = 0;

  ros::Publisher contribution_pub_, estimate_pub_, accounting_pub_, status_pub_;
  std::vector<ros::Subscriber> input_subs_;
  ros::Subscriber contribution_sub_, initial_pose_sub_, reset_sub_, faults_sub_;
  ros::ServiceServer command_srv_, accounting_srv_;
  ros::Timer cycle_timer_, diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace fusion_nodes
