#include "state_fusion_core.h"

#include <fusion_msgs/SensorStatus.h>
#include <ros/console.h>

#include <stdexcept>

#include "fusion_nodes/planar_pose_conversions.h"
#include "fusion_nodes/state/reading_conversions.h"

namespace fusion_nodes {
namespace fc = fusion_core::state;
using Lifecycle = fusion_msgs::SensorStatus;
using Estimate = fusion_msgs::NodeEstimate;

StateFusionCore::StateFusionCore(const std::string& name, StateNodeParams params,
                                 const ParamSource& pnh, Environment env)
    : name_(name),
      params_(std::move(params)),
      env_(std::move(env)),
      loader_("fusion_nodes", "fusion_nodes::LogicalSensor") {
  try {
    sensor_ = loader_.createUniqueInstance(params_.sensor_type);
  } catch (const pluginlib::PluginlibException& e) {
    throw std::runtime_error("parameter " + pnh.resolve("sensor/type") + ": cannot load '" +
                             params_.sensor_type + "': " + e.what());
  }
  sensor_->initialize(name_, *pnh.child("sensor"), *env_.inputs, this);
  params_.filter.measurement = sensor_->model();
  try {
    fc::checkNodeSpec(params_.filter);
  } catch (const fc::ConfigError& e) {
    throw std::runtime_error("node " + pnh.resolve("") + ": " + e.what());
  }
  buildFilter(params_.filter.initial_pose, params_.filter.initial_covariance, now());
  registerControl();
}

StateFusionCore::~StateFusionCore() = default;

void StateFusionCore::buildFilter(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance,
                                  double stamp) {
  fc::NodeSpec spec = params_.filter;
  spec.initial_pose = pose;
  spec.initial_covariance = covariance;
  filter_ = makeStateFilter(spec);
  filter_->reset(stamp);
}

void StateFusionCore::registerControl() {
  const std::string topic = env_.inputs->resolve(params_.control_topic);
  SensorInputs& in = *env_.inputs;
  switch (params_.control_source) {
    case ControlSource::kIncrement:
      // u holds over the increment's interval, from its start.
      in.add(makeTopicInput<fusion_msgs::OdometryIncrement>(
          topic, 50, [this](const fusion_msgs::OdometryIncrement::ConstPtr& m) {
            addControl(m->start.toSec(), controlFromIncrement(*m));
          }));
      break;
    case ControlSource::kTwist:
      in.add(makeTopicInput<geometry_msgs::Twist>(topic, 50,
                                                  [this](const geometry_msgs::Twist::ConstPtr& m) {
                                                    addControl(now(), controlFromTwist(*m));
                                                  }));
      break;
    case ControlSource::kOdometry:
      in.add(makeTopicInput<nav_msgs::Odometry>(
          topic, 50, [this](const nav_msgs::Odometry::ConstPtr& m) {
            addControl(m->header.stamp.toSec(), controlFromTwist(m->twist.twist));
          }));
      break;
    case ControlSource::kNone:
      break;
  }
}

void StateFusionCore::startClockIfNeeded(double stamp) {
  // Built before the clock ran (simulated time 0): start at the first datum instead of
  // predicting across the whole epoch.
  if (filter_->lastUpdate() == 0.0 && stamp > 0.0) filter_->reset(stamp);
}

void StateFusionCore::addControl(double stamp, const std::optional<fc::Control>& u) {
  if (u) startClockIfNeeded(stamp);
  if (!u || !filter_->addControl(stamp, *u)) {
    ++counts_.bad_controls;
    return;
  }
  ++counts_.controls;
}

void StateFusionCore::offer(const StateReading& reading) {
  last_own_ = now();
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
  env_.send(msg);
  ++counts_.sent;
}

void StateFusionCore::receive(const fusion_msgs::InformationContribution& msg) {
  if (msg.sender == name_) return;
  if (sensor_->lifecycle() == Lifecycle::LIFECYCLE_REMOVED) {
    ++counts_.dropped_removed;
    return;
  }
  if (!incoming_up_) {
    ++counts_.dropped_link_in;
    return;
  }
  startClockIfNeeded(msg.header.stamp.toSec());
  const double t = now();
  switch (filter_->receive(msg, t)) {
    case ReceiveOutcome::kQueued:
      last_peer_ = t;
      break;
    case ReceiveOutcome::kWrongLayout:
      ++counts_.wrong_layout;
      ROS_WARN_THROTTLE(5.0,
                        "%s: contribution from '%s' with layout '%s' (n = %d) refused: "
                        "this node exchanges '%s' (n = %d)",
                        name_.c_str(), msg.sender.c_str(), msg.layout.c_str(), msg.state_dim,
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

std::optional<Estimate> StateFusionCore::cycle() {
  ++counts_.cycles;
  filter_->assimilate();
  if (sensor_->lifecycle() == Lifecycle::LIFECYCLE_REMOVED) return std::nullopt;
  const double t = now();
  // Predicted to now, so that the selector's output and tf are current.
  const fc::CommonEstimate e = filter_->predictedEstimate(t);
  const Eigen::MatrixXd P = filter_->covariance();
  const bool healthy = covarianceHealthy(P) && e.mean.allFinite();
  Estimate msg;
  msg.header.stamp.fromSec(e.stamp);
  msg.header.frame_id = params_.map_frame;
  msg.node = name_;
  msg.status = nodeStatus(t, healthy);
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
  return msg;
}

std::uint8_t StateFusionCore::nodeStatus(double now, bool healthy) const {
  if (!healthy) return Estimate::STATUS_FAILED;
  const bool own = sensor_->lifecycle() != Lifecycle::LIFECYCLE_ANNULLED &&
                   now - last_own_ <= params_.sensor_timeout;
  const bool peers = now - last_peer_ <= params_.peer_timeout;
  if (own && peers) return Estimate::STATUS_OK;
  if (peers) return Estimate::STATUS_NO_SENSOR;
  if (own) return Estimate::STATUS_ISOLATED;
  return Estimate::STATUS_PREDICTING;
}

bool StateFusionCore::setPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  if (!msg.header.frame_id.empty() && msg.header.frame_id != params_.map_frame) {
    ROS_WARN("%s: initial pose in frame '%s' ignored (expected '%s')", name_.c_str(),
             msg.header.frame_id.c_str(), params_.map_frame.c_str());
    return false;
  }
  const auto m = planarFromPose(msg.pose);
  if (!m || !covarianceHealthy(m->covariance)) {
    ROS_WARN(
        "%s: initial pose ignored: not finite, or its x, y, yaw covariance is not "
        "positive definite",
        name_.c_str());
    return false;
  }
  const double stamp = msg.header.stamp.isZero() ? now() : msg.header.stamp.toSec();
  buildFilter(m->pose, m->covariance, stamp);
  sensor_->poseReset(m->pose);
  ++counts_.pose_resets;
  ROS_INFO("%s: pose set to (%.3f, %.3f, %.3f)", name_.c_str(), m->pose.x(), m->pose.y(),
           m->pose.z());
  return true;
}

void StateFusionCore::reset() {
  buildFilter(params_.filter.initial_pose, params_.filter.initial_covariance, now());
  sensor_->poseReset(params_.filter.initial_pose);
  ++counts_.filter_resets;
}

void StateFusionCore::command(const fusion_msgs::SensorCommand::Request& req,
                              fusion_msgs::SensorCommand::Response& res) {
  using Cmd = fusion_msgs::SensorCommand::Request;
  res.success = true;
  switch (req.command) {
    case Cmd::ENABLE:
      if (sensor_->lifecycle() == Lifecycle::LIFECYCLE_REMOVED) {
        // Rejoining: a fresh filter at its last estimate but uninformative (the thesis's
        // P(0|0) = 1000 I), so that it reconverges from its peers' contributions and the
        // selector does not pick it before (its stale estimate is not to be trusted).
        buildFilter(filter_->estimate().mean, Eigen::Matrix3d::Identity() * 1000.0, now());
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
      reset();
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
}

fusion_msgs::NodeAccounting StateFusionCore::accounting(const ros::Time& now) const {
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

}  // namespace fusion_nodes
