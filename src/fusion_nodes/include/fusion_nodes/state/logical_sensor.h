#pragma once
// The state logical sensor (thesis 2.3.2, 2.4.2: SensorLogico / SenEstado), a pluginlib base
// class loaded by the state-fusion node (fusion_nodes/StateFusion). A plugin reads its
// physical sensor's messages (leer_dato), converts them into readings of one measurement model
// (VectEstado) and hands them to deliver(); this base class does what every sensor shares:
//   create/add      initialize(): reads the sensor's parameters (~sensor/...) and registers
//                   its input topics (listen()): the host subscribes to them (the nodelet) or
//                   feeds them from a bag (the offline tool, fusion_state_offline);
//   annul/restore   annul(), restore(): readings are counted but not fused, or fused again;
//   eliminate       eliminate(): the sensor leaves the fusion (restore() rejoins);
//   time sync       the common clock is the host's (ROS time, simulated under /use_sim_time;
//                   the bag's time offline); a
//                   reading stamped in the future beyond future_tolerance, a duplicate or one
//                   older than the previous reading is rejected and counted;
//   status query    status(): fusion_msgs/SensorStatus (life cycle, period, counts);
//   commands        sampling period (one reading per period), operating mode, focus
//                   (sensor-specific: refused unless the plugin overrides them).
// Plugins list: state_sensor_plugins.xml. Callbacks run one at a time (the node's queue).

#include <fusion_core/state/state_types.h>
#include <fusion_msgs/SensorStatus.h>
#include <ros/message_traits.h>
#include <ros/node_handle.h>
#include <ros/serialization.h>
#include <tf2_ros/buffer.h>

#include <Eigen/Core>

#include <boost/make_shared.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "fusion_nodes/state/param_source.h"
#include "fusion_nodes/state/state_filter.h"

namespace fusion_nodes {

// One reading in the measurement space of the sensor's model.
struct StateReading {
  double stamp = 0.0;  // s, when the physical sensor observed
  double request_stamp = std::numeric_limits<double>::quiet_NaN();  // polled sensors only
  fusion_core::state::MeasurementVector z;
  // The message's own covariance of z (empty when it has none), used when the node's
  // `covariance` parameter is `reading` (otherwise the fixed measurement_variance).
  fusion_core::state::MeasurementMatrix covariance;
};

// Time synchronisation of one reading against the common clock and the sensor's previous one.
enum class StampCheck { kOk, kBad, kFuture, kDuplicate, kOutOfOrder };
StampCheck checkStamp(double stamp, double now, double previous, double future_tolerance);
// The rejection reason counted for a check that failed ("future stamp", ...).
const char* stampRejection(StampCheck check);

// What the node offers its logical sensor.
class SensorHost {
 public:
  virtual ~SensorHost() = default;
  virtual void offer(const StateReading& reading) = 0;
  virtual tf2_ros::Buffer& tfBuffer() = 0;
  // The node's current common-state estimate (x, y, theta) in the map frame.
  virtual Eigen::Vector3d currentPose() const = 0;
  // s, the common clock (ROS time live, the bag's time offline).
  virtual double now() const = 0;
};

// One input topic of a node (its sensor's, its control input's), typed by its handler: the
// host connects it live (a subscription) or offline (a bag's messages of that topic).
struct TopicInput {
  std::string topic;  // resolved
  std::uint32_t queue_size = 10;
  std::string datatype, md5sum;
  std::function<ros::Subscriber(ros::NodeHandle&)> subscribe;
  // Deserialises one message of the topic's type and handles it.
  std::function<void(ros::serialization::IStream&)> handle_serialized;
};

template <class M>
TopicInput makeTopicInput(const std::string& topic, std::uint32_t queue_size,
                          std::function<void(const boost::shared_ptr<const M>&)> handler) {
  TopicInput in;
  in.topic = topic;
  in.queue_size = queue_size;
  in.datatype = ros::message_traits::datatype<M>();
  in.md5sum = ros::message_traits::md5sum<M>();
  in.subscribe = [topic, queue_size, handler](ros::NodeHandle& nh) {
    return nh.subscribe<M>(topic, queue_size, handler);
  };
  in.handle_serialized = [handler](ros::serialization::IStream& stream) {
    auto m = boost::make_shared<M>();
    ros::serialization::deserialize(stream, *m);
    handler(m);
  };
  return in;
}

// Where a node's inputs are registered.
class SensorInputs {
 public:
  virtual ~SensorInputs() = default;
  // A relative topic resolved in the robot's namespace (robotTopic).
  virtual std::string resolve(const std::string& topic) const = 0;
  virtual void add(TopicInput input) = 0;
};

class LogicalSensor {
 public:
  virtual ~LogicalSensor() = default;

  // Create/add. pnh is the sensor's own parameter namespace (~sensor); the sensor registers
  // its topics in `inputs`. Throws std::runtime_error naming a wrong parameter.
  void initialize(const std::string& name, const ParamSource& pnh, SensorInputs& inputs,
                  SensorHost* host);

  // The measurement model of the readings (with the beacons' geometry, a GNSS lever arm);
  // fixed once initialised.
  virtual fusion_core::state::MeasurementSpec model() const = 0;

  void annul();
  void restore();
  void eliminate();
  std::uint8_t lifecycle() const { return lifecycle_; }
  bool active() const {
    return lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_ACTIVE ||
           lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_CREATED;
  }

  fusion_msgs::SensorStatus status(const ros::Time& now) const;
  // Rejections by reason (time sync, conversion), for /diagnostics.
  const std::map<std::string, std::uint64_t>& rejections() const { return rejections_; }
  std::uint64_t skipped() const { return skipped_; }
  std::uint64_t annulledReadings() const { return annulled_; }
  std::uint64_t delivered() const { return delivered_; }
  double samplingPeriod() const { return sampling_period_; }
  double lastStamp() const { return last_stamp_; }

  // Commands. False with *why set when refused.
  bool setSamplingPeriod(double period, std::string* why);
  virtual bool setMode(const std::string& mode, std::string* why);
  virtual bool setFocus(const std::vector<double>& focus, std::string* why);

  // The robot's pose in the map was set (set pose, rviz initialpose): a sensor that measures
  // relative to a start point re-anchors so that its next reading agrees with `pose`.
  virtual void poseReset(const Eigen::Vector3d& pose) { (void)pose; }

 protected:
  // Reads the plugin's own parameters and registers its topics (listen()).
  virtual void onInitialize(const ParamSource& pnh, SensorInputs& inputs) = 0;

  // Registers a topic (relative: in the robot's namespace) handled by `callback` of the plugin.
  template <class M, class T>
  void listen(SensorInputs& inputs, const std::string& topic, std::uint32_t queue_size,
              void (T::*callback)(const boost::shared_ptr<const M>&)) {
    T* self = static_cast<T*>(this);
    inputs.add(makeTopicInput<M>(
        inputs.resolve(topic), queue_size,
        [self, callback](const boost::shared_ptr<const M>& m) { (self->*callback)(m); }));
  }

  // A converted reading: life cycle, time sync and sampling period, then to the node.
  void deliver(const StateReading& reading);
  // A message that could not be converted, counted under `reason`.
  void reject(const std::string& reason);

  const std::string& name() const { return name_; }
  SensorHost& host() { return *host_; }

 private:
  std::string name_;
  SensorHost* host_ = nullptr;
  std::uint8_t lifecycle_ = fusion_msgs::SensorStatus::LIFECYCLE_CREATED;
  double future_tolerance_ = 0.1;  // s
  double sampling_period_ = 0.0;   // s, 0: every reading
  double expected_period_ = 1.0;   // s, for the FAILED state
  double stale_periods_ = 5.0;
  double last_stamp_ = -std::numeric_limits<double>::infinity();
  double last_used_ = -std::numeric_limits<double>::infinity();
  std::uint64_t received_ = 0, delivered_ = 0, skipped_ = 0, annulled_ = 0, rejected_ = 0;
  std::map<std::string, std::uint64_t> rejections_;
};

// A relative topic name resolved in the namespace above the state-fusion nodes' own (theirs
// is <robot>/fusion), where the robot's topics are (sensors, control, sim/faults,
// initialpose); absolute names are kept.
std::string robotTopic(const std::string& fusion_ns, const std::string& topic);
std::string robotTopic(const ros::NodeHandle& fusion_nh, const std::string& topic);

// Reads a non-negative number parameter; throws std::runtime_error naming it.
double nonNegativeParam(const ParamSource& pnh, const std::string& key, double fallback);
// Reads a list of numbers (`size` of them unless 0); throws std::runtime_error naming it when
// it is missing and required, not a list, of another size or holds a non-number.
std::vector<double> numberListParam(const ParamSource& pnh, const std::string& key,
                                    std::size_t size, bool required,
                                    const std::vector<double>& fallback);
// Reads a required string parameter.
std::string requiredParam(const ParamSource& pnh, const std::string& key);

}  // namespace fusion_nodes
