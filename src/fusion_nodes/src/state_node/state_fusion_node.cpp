#include "state_fusion_node.h"

#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/SensorStatus.h>

#include <cmath>
#include <stdexcept>

#include "fusion_nodes/planar_pose_conversions.h"
#include "fusion_nodes/state/reading_conversions.h"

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
    : name_(lastComponent(name)),
      params_(readStateNodeParams(pnh, name_)),
      tf_buffer_(std::make_unique<tf2_ros::Buffer>()),
      tf_listener_(std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh)),
      loader_("fusion_nodes", "fusion_nodes::LogicalSensor") {
  try {
    sensor_ = loader_.createUniqueInstance(params_.sensor_type);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("parameter " + pnh.resolveName("sensor/type") + ": cannot load '" +
                             params_.sensor_type + "': " + e.what());
  }
  ros::NodeHandle sensor_pnh(pnh, "sensor");
  sensor_->initialize(name_, nh, sensor_pnh, this);
  params_.filter.measurement = sensor_->model();
  try {
    fc::checkNodeSpec(params_.filter);
  } catch (const fc::ConfigError& e) {
    throw std::runtime_error("node " + pnh.getNamespace() + ": " + e.what());
  }
  buildFilter(params_.filter.initial_pose, params_.filter.initial_covariance,
              ros::Time::now().toSec());

  contribution_pub_ =
      nh.advertise<fusion_msgs::InformationContribution>(params_.contributions_topic, 50);
  estimate_pub_ = nh.advertise<Estimate>(params_.estimates_topic, 20);
  accounting_pub_ = nh.advertise<fusion_msgs::NodeAccounting>("accounting", 10);
  status_pub_ = nh.advertise<Lifecycle>("sensor_status", 10, true);
  // Own contributions come back on the same topic and are skipped by sender name.
  contribution_sub_ =
      nh.subscribe(params_.contributions_topic, 100, &StateFusionNode::onContribution, this,
                   ros::TransportHints().tcpNoDelay());
  subscribeControl(nh);
  initial_pose_sub_ =
      nh.subscribe(robotTopic(nh, "initialpose"), 5, &StateFusionNode::onInitialPose, this);
  reset_sub_ = nh.subscribe("reset", 5, &StateFusionNode::onReset, this);
  if (!params_.link_name.empty()) {
    faults_sub_ =
        nh.subscribe(robotTopic(nh, params_.faults_topic), 5, &StateFusionNode::onFaults, this);
  }
  command_srv_ = pnh.advertiseService("command", &StateFusionNode::onCommand, this);
  accounting_srv_ = pnh.advertiseService("accounting", &StateFusionNode::onAccounting, this);
  cycle_timer_ =
      nh.createTimer(ros::Duration(params_.cycle_period), &StateFusionNode::onCycle, this);

  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, name);
  diagnostics_->setHardwareID("state_fusion");
  diagnostics_->add("state fusion node " + name_, this, &StateFusionNode::diagnose);
  diagnostics_timer_ =
      nh.createTimer(ros::Duration(params_.diagnostic_period), [this](const ros::TimerEvent&) {
        diagnostics_->update();
        accounting_pub_.publish(accounting(ros::Time::now()));
      });
  publishStatus();
}

StateFusionNode::~StateFusionNode() = default;

void StateFusionNode::buildFilter(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance,
                                  double stamp) {
  fc::NodeSpec spec = params_.filter;
  spec.initial_pose = pose;
  spec.initial_covariance = covariance;
  filter_ = makeStateFilter(spec);
  filter_->reset(stamp);
}

void StateFusionNode::subscribeControl(ros::NodeHandle& nh) {
  const std::string topic = robotTopic(nh, params_.control_topic);
  switch (params_.control_source) {
    case ControlSource::kIncrement:
      control_sub_ = nh.subscribe(topic, 50, &StateFusionNode::onIncrementControl, this);
      break;
    case ControlSource::kTwist:
      control_sub_ = nh.subscribe(topic, 50, &StateFusionNode::onTwistControl, this);
      break;
    case ControlSource::kOdometry:
      control_sub_ = nh.subscribe(topic, 50, &StateFusionNode::onOdometryControl, this);
      break;
    case ControlSource::kNone:
      break;
  }
}

// u holds over the increment's interval, from its start.
void StateFusionNode::onIncrementControl(const fusion_msgs::OdometryIncrement::ConstPtr& m) {
  addControl(m->start.toSec(), controlFromIncrement(*m));
}

void StateFusionNode::onTwistControl(const geometry_msgs::Twist::ConstPtr& m) {
  addControl(ros::Time::now().toSec(), controlFromTwist(*m));
}

void StateFusionNode::onOdometryControl(const nav_msgs::Odometry::ConstPtr& m) {
  addControl(m->header.stamp.toSec(), controlFromTwist(m->twist.twist));
}

void StateFusionNode::startClockIfNeeded(double stamp) {
  // Built before the clock ran (simulated time 0): start at the first datum instead of
  // predicting across the whole epoch.
  if (filter_->lastUpdate() == 0.0 && stamp > 0.0) filter_->reset(stamp);
}

void StateFusionNode::addControl(double stamp, const std::optional<fc::Control>& u) {
  if (u) startClockIfNeeded(stamp);
  if (!u || !filter_->addControl(stamp, *u)) {
    ++counts_.bad_controls;
    return;
  }
  ++counts_.controls;
}

void StateFusionNode::offer(const StateReading& reading) {
  last_own_ = ros::Time::now().toSec();
  startClockIfNeeded(reading.stamp);
  fc::SensorReading r;
  r.slot = filter_->slots();
  r.stamp = reading.stamp;
  r.request_stamp = reading.request_stamp;
  r.z = reading.z;
  r.R = reading.covariance;
  fusion_msgs::InformationContribution msg;
  bool send = false;
  const auto outcome = filter_->observe(r, &msg, &send);
  ++counts_.own_outcomes[static_cast<int>(outcome)];
  if (!send) return;
  if (!outgoing_up_) {
    ++counts_.dropped_link_out;
    return;
  }
  contribution_pub_.publish(msg);
  ++counts_.sent;
}

void StateFusionNode::onContribution(const fusion_msgs::InformationContribution::ConstPtr& msg) {
  if (msg->sender == name_) return;
  if (sensor_->lifecycle() == Lifecycle::LIFECYCLE_REMOVED) {
    ++counts_.dropped_removed;
    return;
  }
  if (!incoming_up_) {
    ++counts_.dropped_link_in;
    return;
  }
  startClockIfNeeded(msg->header.stamp.toSec());
  switch (filter_->receive(*msg, ros::Time::now().toSec())) {
    case ReceiveOutcome::kQueued:
      last_peer_ = ros::Time::now().toSec();
      break;
    case ReceiveOutcome::kWrongLayout:
      ++counts_.wrong_layout;
      ROS_WARN_THROTTLE(5.0,
                        "%s: contribution from '%s' with layout '%s' (n = %d) refused: "
                        "this node exchanges '%s' (n = %d)",
                        name_.c_str(), msg->sender.c_str(), msg->layout.c_str(), msg->state_dim,
                        fc::layoutName(params_.filter.layout), filter_->exchangedDim());
      break;
    case ReceiveOutcome::kMalformed:
      ++counts_.malformed;
      break;
    case ReceiveOutcome::kFuture:
      ++counts_.future;
      break;
    case ReceiveOutcome::kOverflow:
      ++counts_.overflow;
      break;
    case ReceiveOutcome::kOwn:
      break;
  }
}

void StateFusionNode::onCycle(const ros::TimerEvent&) {
  ++counts_.cycles;
  filter_->assimilate();
  const ros::Time now = ros::Time::now();
  if (sensor_->lifecycle() != Lifecycle::LIFECYCLE_REMOVED) publishEstimate(now);
  publishStatus();
}

std::uint8_t StateFusionNode::nodeStatus(const ros::Time& now, bool healthy) const {
  if (!healthy) return Estimate::STATUS_FAILED;
  const bool own = sensor_->lifecycle() != Lifecycle::LIFECYCLE_ANNULLED &&
                   now.toSec() - last_own_ <= params_.sensor_timeout;
  const bool peers = now.toSec() - last_peer_ <= params_.peer_timeout;
  if (own && peers) return Estimate::STATUS_OK;
  if (peers) return Estimate::STATUS_NO_SENSOR;
  if (own) return Estimate::STATUS_ISOLATED;
  return Estimate::STATUS_PREDICTING;
}

void StateFusionNode::publishEstimate(const ros::Time& now) {
  // Predicted to now, so that the selector's output and tf are current.
  const fc::CommonEstimate e = filter_->predictedEstimate(now.toSec());
  const Eigen::MatrixXd P = filter_->covariance();
  const bool healthy = covarianceHealthy(P) && e.mean.allFinite();
  Estimate msg;
  msg.header.stamp.fromSec(e.stamp);
  msg.header.frame_id = params_.map_frame;
  msg.node = name_;
  msg.status = nodeStatus(now, healthy);
  msg.pose = toPoseWithCovariance(e.mean, e.covariance);
  msg.state_names = filter_->stateNames();
  const Eigen::VectorXd x = filter_->state();
  msg.state.assign(x.data(), x.data() + x.size());
  msg.state_covariance.resize(static_cast<std::size_t>(P.size()));
  for (int r = 0; r < P.rows(); ++r) {
    for (int c = 0; c < P.cols(); ++c) msg.state_covariance[r * P.cols() + c] = P(r, c);
  }
  if (!healthy) {
    ROS_ERROR_THROTTLE(5.0,
                       "%s: covariance not positive definite or estimate not finite; "
                       "call reset or set pose",
                       name_.c_str());
  }
  estimate_pub_.publish(msg);
}

void StateFusionNode::publishStatus() {
  const fusion_msgs::SensorStatus s = sensor_->status(ros::Time::now());
  if (s.lifecycle == published_lifecycle_) return;
  published_lifecycle_ = s.lifecycle;
  status_pub_.publish(s);
}

void StateFusionNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  if (!msg->header.frame_id.empty() && msg->header.frame_id != params_.map_frame) {
    ROS_WARN("%s: initial pose in frame '%s' ignored (expected '%s')", name_.c_str(),
             msg->header.frame_id.c_str(), params_.map_frame.c_str());
    return;
  }
  const auto m = planarFromPose(msg->pose);
  if (!m || !covarianceHealthy(m->covariance)) {
    ROS_WARN(
        "%s: initial pose ignored: not finite, or its x, y, yaw covariance is not "
        "positive definite",
        name_.c_str());
    return;
  }
  const double stamp =
      msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec();
  buildFilter(m->pose, m->covariance, stamp);
  sensor_->poseReset(m->pose);
  ++counts_.pose_resets;
  ROS_INFO("%s: pose set to (%.3f, %.3f, %.3f)", name_.c_str(), m->pose.x(), m->pose.y(),
           m->pose.z());
}

void StateFusionNode::onReset(const std_msgs::Empty::ConstPtr&) {
  buildFilter(params_.filter.initial_pose, params_.filter.initial_covariance,
              ros::Time::now().toSec());
  sensor_->poseReset(params_.filter.initial_pose);
  ++counts_.filter_resets;
}

void StateFusionNode::onFaults(const fusion_msgs::FaultState::ConstPtr& msg) {
  for (const auto& link : msg->links) {
    if (link.name == params_.link_name) {
      incoming_up_ = link.incoming_up;
      outgoing_up_ = link.outgoing_up;
    }
  }
}

bool StateFusionNode::onCommand(fusion_msgs::SensorCommand::Request& req,
                                fusion_msgs::SensorCommand::Response& res) {
  using Cmd = fusion_msgs::SensorCommand::Request;
  res.success = true;
  switch (req.command) {
    case Cmd::ENABLE:
      if (sensor_->lifecycle() == Lifecycle::LIFECYCLE_REMOVED) {
        // Rejoining: a fresh filter at its last estimate but uninformative (the thesis's
        // P(0|0) = 1000 I), so that it reconverges from its peers' contributions and the
        // selector does not pick it before (its stale estimate is not to be trusted).
        buildFilter(filter_->estimate().mean, Eigen::Matrix3d::Identity() * 1000.0,
                    ros::Time::now().toSec());
        ++counts_.filter_resets;
      }
      sensor_->restore();
      res.message = "sensor " + name_ + " fused again";
      break;
    case Cmd::ANNUL:
      sensor_->annul();
      res.message = "sensor " + name_ + " annulled: its node keeps assimilating its peers";
      break;
    case Cmd::RESET:
      onReset(nullptr);
      res.message = "filter of " + name_ + " restarted from its initial state";
      break;
    case Cmd::REMOVE:
      sensor_->eliminate();
      res.message = "sensor " + name_ + " left the fusion (ENABLE rejoins)";
      break;
    case Cmd::SET_PERIOD:
      res.success = sensor_->setSamplingPeriod(req.period, &res.message);
      if (res.success) res.message = "sampling period " + std::to_string(req.period) + " s";
      break;
    case Cmd::SET_MODE:
      res.success = sensor_->setMode(req.mode, &res.message);
      break;
    case Cmd::FOCUS:
      res.success = sensor_->setFocus(req.focus, &res.message);
      break;
    default:
      res.success = false;
      res.message = "unknown command " + std::to_string(req.command);
  }
  res.lifecycle = sensor_->lifecycle();
  publishStatus();
  return true;
}

fusion_msgs::NodeAccounting StateFusionNode::accounting(const ros::Time& now) const {
  fusion_msgs::NodeAccounting a;
  a.header.stamp = now;
  a.node = name_;
  const fc::NodeStats& s = filter_->stats();
  a.slots = filter_->slots();
  a.readings = s.readings;
  a.validated = s.validated;
  a.internal_rejected = s.internal_rejected;
  a.late = s.late;
  a.obsolete = s.obsolete;
  a.invalid = s.invalid;
  const auto& r = sensor_->rejections();
  const auto count = [&r](const char* reason) {
    const auto it = r.find(reason);
    return it == r.end() ? 0u : static_cast<std::uint32_t>(it->second);
  };
  a.future = count("future stamp");
  a.out_of_order = count("out of order") + count("duplicate");
  a.annulled = static_cast<std::uint32_t>(sensor_->annulledReadings());
  for (const PeerAccount& p : filter_->peers()) {
    fusion_msgs::PeerCounters c;
    c.sender = p.sender;
    c.sender_slots = p.counters.slots_seen;
    c.received = p.counters.received;
    c.not_received = p.counters.notReceived(p.counters.slots_seen);
    c.validated = p.counters.validated;
    c.rejected = p.counters.rejected + p.malformed;
    c.obsolete = p.counters.obsolete;
    c.overflow = p.counters.overflow;
    c.untestable = p.counters.untestable;
    c.wrong_layout = p.wrong_layout;
    c.future = p.counters.future;
    c.duplicate = p.counters.duplicate;
    a.peers.push_back(c);
  }
  return a;
}

bool StateFusionNode::onAccounting(fusion_msgs::GetAccounting::Request&,
                                   fusion_msgs::GetAccounting::Response& res) {
  res.accounting = accounting(ros::Time::now());
  return true;
}

void StateFusionNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using D = diagnostic_msgs::DiagnosticStatus;
  const ros::Time now = ros::Time::now();
  const Eigen::MatrixXd P = filter_->covariance();
  const bool healthy = covarianceHealthy(P);
  const std::uint8_t node_status = nodeStatus(now, healthy);
  const auto lifecycle = sensor_->status(now);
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
    status.addf("reading rate", "%.2f Hz", (sensor_->delivered() - last_delivered_) / dt);
    status.addf("contribution rate (sent)", "%.2f Hz", (counts_.sent - last_sent_) / dt);
  }
  last_report_ = now;
  last_delivered_ = sensor_->delivered();
  last_sent_ = counts_.sent;
  status.add("sensor", params_.sensor_type);
  status.add("model", fc::measurementModelName(params_.filter.measurement));
  status.add("layout", fc::layoutName(params_.filter.layout));
  status.add("life cycle", lifecycle.message);
  status.add("readings received", lifecycle.measurements);
  status.add("readings fused", sensor_->delivered());
  status.add("readings skipped (sampling period)", sensor_->skipped());
  status.add("readings while annulled", sensor_->annulledReadings());
  for (const auto& r : sensor_->rejections()) status.add("rejected: " + r.first, r.second);
  for (int o = 0; o < 5; ++o)
    status.add(std::string("own ") + outcomeName(o), counts_.own_outcomes[o]);
  status.add("last NIS", filter_->stats().last_nis);
  status.add("contributions sent", counts_.sent);
  status.add("peer contributions: wrong layout", counts_.wrong_layout);
  status.add("peer contributions: malformed", counts_.malformed);
  status.add("peer contributions: future stamp", counts_.future);
  status.add("peer contributions: queue overflow", counts_.overflow);
  status.add("dropped: incoming link down", counts_.dropped_link_in);
  status.add("dropped: outgoing link down", counts_.dropped_link_out);
  for (const PeerAccount& p : filter_->peers()) {
    const auto& c = p.counters;
    status.addf("from " + p.sender,
                "received %u, validated %u, rejected %u, obsolete %u, overflow %u, not received %u",
                c.received, c.validated, c.rejected + p.malformed, c.obsolete, c.overflow,
                c.notReceived(c.slots_seen));
  }
  status.add("controls", counts_.controls);
  status.add("controls rejected", counts_.bad_controls);
  status.addf("covariance trace (x, y, theta)", "%.6g", P.topLeftCorner(3, 3).trace());
  status.add("covariance healthy", healthy);
  status.add("cycles", counts_.cycles);
  status.add("pose resets", counts_.pose_resets);
  status.add("filter resets", counts_.filter_resets);
}

}  // namespace fusion_nodes
