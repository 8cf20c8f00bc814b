#include "state_fusion_node.h"

#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/SensorStatus.h>

#include <stdexcept>

namespace fusion_nodes {
namespace fc = fusion_core::state;
using Lifecycle = fusion_msgs::SensorStatus;
using Estimate = fusion_msgs::NodeEstimate;

namespace {

std::string lastComponent(const std::string& name) {
  const auto slash = name.find_last_of('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

const char* outcomeName(int outcome) {
  static const char* const kNames[] = {"validated", "internal rejected", "late", "obsolete",
                                       "invalid"};
  return kNames[outcome];
}

}  // namespace

StateFusionNode::StateFusionNode(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : nh_(nh),
      name_(lastComponent(name)),
      tf_buffer_(std::make_unique<tf2_ros::Buffer>()),
      tf_listener_(std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh)) {
  const RosParamSource params(pnh);
  StateFusionCore::Environment env;
  env.inputs = this;
  env.tf = tf_buffer_.get();
  env.clock = [] { return ros::Time::now().toSec(); };
  env.send = [this](const fusion_msgs::InformationContribution& msg) {
    contribution_pub_.publish(msg);
  };
  core_ = std::make_unique<StateFusionCore>(name_, readStateNodeParams(params, name_), params,
                                            std::move(env));
  const StateNodeParams& p = core_->params();

  contribution_pub_ = nh.advertise<fusion_msgs::InformationContribution>(p.contributions_topic, 50);
  estimate_pub_ = nh.advertise<Estimate>(p.estimates_topic, 20);
  accounting_pub_ = nh.advertise<fusion_msgs::NodeAccounting>("accounting", 10);
  status_pub_ = nh.advertise<Lifecycle>("sensor_status", 10, true);
  // Own contributions come back on the same topic and are skipped by sender name.
  contribution_sub_ = nh.subscribe(p.contributions_topic, 100, &StateFusionNode::onContribution,
                                   this, ros::TransportHints().tcpNoDelay());
  // The sensor's and the control input's topics, registered while the core was built.
  for (const TopicInput& in : inputs_) input_subs_.push_back(in.subscribe(nh));
  initial_pose_sub_ =
      nh.subscribe(robotTopic(nh, "initialpose"), 5, &StateFusionNode::onInitialPose, this);
  reset_sub_ = nh.subscribe("reset", 5, &StateFusionNode::onReset, this);
  if (!p.link_name.empty()) {
    faults_sub_ = nh.subscribe(robotTopic(nh, p.faults_topic), 5, &StateFusionNode::onFaults, this);
  }
  command_srv_ = pnh.advertiseService("command", &StateFusionNode::onCommand, this);
  accounting_srv_ = pnh.advertiseService("accounting", &StateFusionNode::onAccounting, this);
  cycle_timer_ = nh.createTimer(ros::Duration(p.cycle_period), &StateFusionNode::onCycle, this);

  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, name);
  diagnostics_->setHardwareID("state_fusion");
  diagnostics_->add("state fusion node " + name_, this, &StateFusionNode::diagnose);
  diagnostics_timer_ =
      nh.createTimer(ros::Duration(p.diagnostic_period), [this](const ros::TimerEvent&) {
        diagnostics_->update();
        accounting_pub_.publish(core_->accounting(ros::Time::now()));
      });
  publishStatus();
}

StateFusionNode::~StateFusionNode() = default;

void StateFusionNode::onContribution(const fusion_msgs::InformationContribution::ConstPtr& msg) {
  core_->receive(*msg);
}

void StateFusionNode::onCycle(const ros::TimerEvent&) {
  const auto estimate = core_->cycle();
  if (estimate) estimate_pub_.publish(*estimate);
  publishStatus();
}

void StateFusionNode::publishStatus() {
  const fusion_msgs::SensorStatus s = core_->sensor().status(ros::Time::now());
  if (s.lifecycle == published_lifecycle_) return;
  published_lifecycle_ = s.lifecycle;
  status_pub_.publish(s);
}

void StateFusionNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  core_->setPose(*msg);
}

void StateFusionNode::onReset(const std_msgs::Empty::ConstPtr&) { core_->reset(); }

void StateFusionNode::onFaults(const fusion_msgs::FaultState::ConstPtr& msg) {
  for (const auto& link : msg->links) {
    if (link.name == core_->params().link_name) core_->setLinks(link.incoming_up, link.outgoing_up);
  }
}

bool StateFusionNode::onCommand(fusion_msgs::SensorCommand::Request& req,
                                fusion_msgs::SensorCommand::Response& res) {
  core_->command(req, res);
  publishStatus();
  return true;
}

bool StateFusionNode::onAccounting(fusion_msgs::GetAccounting::Request&,
                                   fusion_msgs::GetAccounting::Response& res) {
  res.accounting = core_->accounting(ros::Time::now());
  return true;
}

void StateFusionNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using D = diagnostic_msgs::DiagnosticStatus;
  const ros::Time now = ros::Time::now();
  const Eigen::MatrixXd P = core_->filter().covariance();
  const bool healthy = covarianceHealthy(P);
  const std::uint8_t node_status = core_->nodeStatus(now.toSec(), healthy);
  const auto lifecycle = core_->sensor().status(now);
  if (!healthy) {
    status.summary(D::ERROR, "covariance not positive definite");
  } else if (node_status == Estimate::STATUS_PREDICTING) {
    status.summary(D::WARN, "predicting: no own reading and no peer contribution lately");
  } else if (lifecycle.lifecycle == Lifecycle::LIFECYCLE_FAILED) {
    status.summary(D::WARN, lifecycle.message);
  } else {
    status.summary(D::OK, lifecycle.message);
  }
  // Rates over the time since the previous report.
  const double dt = (now - last_report_).toSec();
  if (dt > 0.0 && !last_report_.isZero()) {
    status.addf("reading rate", "%.2f Hz", (core_->sensor().delivered() - last_delivered_) / dt);
    status.addf("contribution rate (sent)", "%.2f Hz", (core_->counts().sent - last_sent_) / dt);
  }
  last_report_ = now;
  last_delivered_ = core_->sensor().delivered();
  last_sent_ = core_->counts().sent;
  status.add("sensor", core_->params().sensor_type);
  status.add("model", fc::measurementModelName(core_->params().filter.measurement));
  status.add("layout", fc::layoutName(core_->params().filter.layout));
  status.add("life cycle", lifecycle.message);
  status.add("readings received", lifecycle.measurements);
  status.add("readings fused", core_->sensor().delivered());
  status.add("readings skipped (sampling period)", core_->sensor().skipped());
  status.add("readings while annulled", core_->sensor().annulledReadings());
  for (const auto& r : core_->sensor().rejections()) status.add("rejected: " + r.first, r.second);
  for (int o = 0; o < 5; ++o)
    status.add(std::string("own ") + outcomeName(o), core_->counts().own_outcomes[o]);
  status.add("last NIS", core_->filter().stats().last_nis);
  status.add("contributions sent", core_->counts().sent);
  status.add("peer contributions: wrong layout", core_->counts().wrong_layout);
  status.add("peer contributions: malformed", core_->counts().malformed);
  status.add("peer contributions: future stamp", core_->counts().future);
  status.add("peer contributions: queue overflow", core_->counts().overflow);
  status.add("dropped: incoming link down", core_->counts().dropped_link_in);
  status.add("dropped: outgoing link down", core_->counts().dropped_link_out);
  for (const PeerAccount& p : core_->filter().peers()) {
    const auto& c = p.counters;
    status.addf("from " + p.sender,
                "received %u, validated %u, rejected %u, obsolete %u, overflow %u, not received %u",
                c.received, c.validated, c.rejected + p.malformed, c.obsolete, c.overflow,
                c.notReceived(c.slots_seen));
  }
  status.add("controls", core_->counts().controls);
  status.add("controls rejected", core_->counts().bad_controls);
  status.addf("covariance trace (x, y, theta)", "%.6g", P.topLeftCorner(3, 3).trace());
  status.add("covariance healthy", healthy);
  status.add("cycles", core_->counts().cycles);
  status.add("pose resets", core_->counts().pose_resets);
  status.add("filter resets", core_->counts().filter_resets);
}

}  // namespace fusion_nodes
