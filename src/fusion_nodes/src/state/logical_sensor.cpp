#include "fusion_nodes/state/logical_sensor.h"

#include <cmath>
#include <stdexcept>

namespace fusion_nodes {
using Status = fusion_msgs::SensorStatus;

std::string robotTopic(const ros::NodeHandle& fusion_nh, const std::string& topic) {
  return robotTopic(fusion_nh.getNamespace(), topic);
}

std::string robotTopic(const std::string& ns, const std::string& topic) {
  if (topic.empty() || topic[0] == '/' || topic[0] == '~') return topic;
  const auto slash = ns.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "" : ns.substr(0, slash);
  return parent + "/" + topic;
}

double nonNegativeParam(const ParamSource& pnh, const std::string& key, double fallback) {
  const double v = pnh.param(key, fallback);
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw std::runtime_error("parameter " + pnh.resolve(key) + " must be zero or positive");
  }
  return v;
}

std::vector<double> numberListParam(const ParamSource& pnh, const std::string& key,
                                    std::size_t size, bool required,
                                    const std::vector<double>& fallback) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("parameter " + pnh.resolve(key) + " " + what);
  };
  const ParamSource::Shape shape = pnh.shape(key);
  if (shape == ParamSource::Shape::kMissing) {
    if (required) fail("is required");
    return fallback;
  }
  const auto list = pnh.numberList(key);
  if (shape != ParamSource::Shape::kList || (size > 0 && list.size() != size)) {
    fail(size > 0 ? "must be a list of " + std::to_string(size) + " numbers"
                  : "must be a list of numbers");
  }
  std::vector<double> out;
  for (const auto& v : list) {
    if (!v) fail("must hold numbers only");
    out.push_back(*v);
  }
  return out;
}

std::string requiredParam(const ParamSource& pnh, const std::string& key) {
  std::string v;
  if (!pnh.get(key, &v) || v.empty()) {
    throw std::runtime_error("parameter " + pnh.resolve(key) + " is required");
  }
  return v;
}

StampCheck checkStamp(double stamp, double now, double previous, double future_tolerance) {
  if (!std::isfinite(stamp) || stamp <= 0.0) return StampCheck::kBad;
  if (stamp > now + future_tolerance) return StampCheck::kFuture;
  if (stamp == previous) return StampCheck::kDuplicate;
  if (stamp < previous) return StampCheck::kOutOfOrder;
  return StampCheck::kOk;
}

const char* stampRejection(StampCheck check) {
  switch (check) {
    case StampCheck::kBad:
      return "bad stamp";
    case StampCheck::kFuture:
      return "future stamp";
    case StampCheck::kDuplicate:
      return "duplicate";
    case StampCheck::kOutOfOrder:
      return "out of order";
    case StampCheck::kOk:
      break;
  }
  return "";
}

void LogicalSensor::initialize(const std::string& name, const ParamSource& pnh,
                               SensorInputs& inputs, SensorHost* host) {
  name_ = name;
  host_ = host;
  future_tolerance_ = nonNegativeParam(pnh, "future_tolerance", future_tolerance_);
  sampling_period_ = nonNegativeParam(pnh, "sampling_period", sampling_period_);
  expected_period_ = nonNegativeParam(pnh, "expected_period", expected_period_);
  stale_periods_ = nonNegativeParam(pnh, "stale_periods", stale_periods_);
  if (!pnh.param("enabled", true)) lifecycle_ = Status::LIFECYCLE_REMOVED;  // eliminated at start
  onInitialize(pnh, inputs);
}

void LogicalSensor::annul() { lifecycle_ = Status::LIFECYCLE_ANNULLED; }
void LogicalSensor::restore() {
  lifecycle_ = delivered_ > 0 ? Status::LIFECYCLE_ACTIVE : Status::LIFECYCLE_CREATED;
}
void LogicalSensor::eliminate() { lifecycle_ = Status::LIFECYCLE_REMOVED; }

fusion_msgs::SensorStatus LogicalSensor::status(const ros::Time& now) const {
  Status s;
  s.header.stamp = now;
  s.sensor = name_;
  s.kind = Status::KIND_STATE;
  s.lifecycle = lifecycle_;
  const bool stale = expected_period_ > 0.0 && std::isfinite(last_stamp_) &&
                     now.toSec() - last_stamp_ > stale_periods_ * expected_period_;
  if (lifecycle_ == Status::LIFECYCLE_ACTIVE && stale) s.lifecycle = Status::LIFECYCLE_FAILED;
  s.period = sampling_period_ > 0.0 ? sampling_period_ : expected_period_;
  if (std::isfinite(last_stamp_)) s.last_measurement.fromSec(last_stamp_);
  s.measurements = static_cast<std::uint32_t>(received_);
  s.rejected = static_cast<std::uint32_t>(rejected_);
  switch (s.lifecycle) {
    case Status::LIFECYCLE_CREATED:
      s.message = "waiting for the first reading";
      break;
    case Status::LIFECYCLE_ACTIVE:
      s.message = "fused";
      break;
    case Status::LIFECYCLE_ANNULLED:
      s.message = "annulled: readings are not fused";
      break;
    case Status::LIFECYCLE_REMOVED:
      s.message = "eliminated: out of the fusion";
      break;
    default:
      s.message = "no reading for " + std::to_string(stale_periods_) + " expected periods";
  }
  return s;
}

bool LogicalSensor::setSamplingPeriod(double period, std::string* why) {
  if (!(period >= 0.0) || !std::isfinite(period)) {
    *why = "the sampling period must be zero (every reading) or positive";
    return false;
  }
  sampling_period_ = period;
  return true;
}

bool LogicalSensor::setMode(const std::string& mode, std::string* why) {
  *why = "sensor " + name_ + " has no operating mode '" + mode + "'";
  return false;
}

bool LogicalSensor::setFocus(const std::vector<double>& focus, std::string* why) {
  (void)focus;
  *why = "sensor " + name_ + " cannot focus its attention";
  return false;
}

void LogicalSensor::reject(const std::string& reason) {
  ++received_;
  ++rejected_;
  ++rejections_[reason];
}

void LogicalSensor::deliver(const StateReading& reading) {
  const StampCheck check = checkStamp(reading.stamp, host_->now(), last_stamp_, future_tolerance_);
  if (check != StampCheck::kOk) {
    reject(stampRejection(check));
    return;
  }
  ++received_;
  last_stamp_ = reading.stamp;
  if (lifecycle_ == Status::LIFECYCLE_ANNULLED || lifecycle_ == Status::LIFECYCLE_REMOVED) {
    ++annulled_;
    return;
  }
  if (sampling_period_ > 0.0 && reading.stamp - last_used_ < sampling_period_ - 1e-6) {
    ++skipped_;
    return;
  }
  last_used_ = reading.stamp;
  lifecycle_ = Status::LIFECYCLE_ACTIVE;
  ++delivered_;
  host_->offer(reading);
}

}  // namespace fusion_nodes
