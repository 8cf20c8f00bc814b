// The state logical sensors (pluginlib, state_sensor_plugins.xml): each listens to one
// message type (a subscription live, a bag's messages offline), converts it with
// reading_conversions.h and delivers readings of one measurement model. Parameters under the node's
// ~sensor namespace (config/state_fusion_nodes.yaml).
#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2/LinearMath/Quaternion.h>

#include <fusion_core/state/node_factory.h>

#include <cmath>
#include <initializer_list>
#include <map>
#include <pluginlib/class_list_macros.hpp>

#include "fusion_nodes/state/logical_sensor.h"
#include "fusion_nodes/state/reading_conversions.h"

namespace fusion_nodes {
namespace {

StateReading readingOf(double stamp, const Eigen::VectorXd& z) {
  StateReading r;
  r.stamp = stamp;
  r.z = z;
  return r;
}

// The sensor's `model` parameter, one of the models its messages can give.
fusion_core::state::MeasurementSpec modelParam(const ParamSource& pnh, const std::string& fallback,
                                               std::initializer_list<const char*> allowed) {
  const std::string name = pnh.param("model", fallback);
  std::string names;
  for (const char* a : allowed) {
    if (name == a) return fusion_core::state::parseMeasurementModel(name);
    names += (names.empty() ? "" : ", ") + std::string(a);
  }
  throw std::runtime_error("parameter " + pnh.resolve("model") + ": '" + name +
                           "' is not a model this sensor's messages give (" + names + ")");
}

}  // namespace

// sensor_msgs/Imu -> the robot's heading (model compass: the lagged heading theta_c; yaw) from
// its orientation, or its yaw rate (model yaw_rate, the velocity layout) from its angular
// velocity; through tf when the IMU is mounted rotated (base_frame -> the message's frame).
class ImuSensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override { return model_; }

 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    model_ = modelParam(pnh, "compass", {"compass", "yaw", "yaw_rate"});
    base_frame_ = pnh.param("base_frame", "base_link");
    use_tf_ = pnh.param("use_tf", true);
    listen(inputs, pnh.param("topic", "compass/imu"), 20, &ImuSensor::onImu);
  }

  // base_frame -> the IMU's frame; false (counted) when tf does not have it yet.
  bool mountOf(const std::string& frame, tf2::Quaternion* mount) {
    *mount = tf2::Quaternion::getIdentity();
    if (!use_tf_ || frame.empty() || frame == base_frame_) return true;
    const auto it = mounts_.find(frame);
    if (it != mounts_.end()) {
      *mount = it->second;
      return true;
    }
    try {
      const auto t = host().tfBuffer().lookupTransform(base_frame_, frame, ros::Time(0));
      const auto& q = t.transform.rotation;
      *mount = tf2::Quaternion(q.x, q.y, q.z, q.w);
      mounts_[frame] = *mount;  // a mount is static
      return true;
    } catch (const std::exception&) {
      reject("no transform");
      return false;
    }
  }

  void onImu(const sensor_msgs::Imu::ConstPtr& msg) {
    tf2::Quaternion mount;
    if (!mountOf(msg->header.frame_id, &mount)) return;
    double value = 0.0;
    double variance = std::nan("");
    if (model_.kind == fusion_core::state::MeasurementKind::kYawRate) {
      const auto rate = baseYawRateFromImu(*msg, mount);
      if (!rate) {
        reject("no angular velocity");
        return;
      }
      value = rate->rate;
      variance = rate->variance;
    } else {
      const auto yaw = baseYawFromImu(*msg, mount);
      if (!yaw) {
        reject("no orientation");
        return;
      }
      value = *yaw;
      variance = imuYawVariance(*msg);
    }
    StateReading r = readingOf(msg->header.stamp.toSec(), Eigen::VectorXd::Constant(1, value));
    if (std::isfinite(variance)) r.covariance = Eigen::MatrixXd::Constant(1, 1, variance);
    deliver(r);
  }

  fusion_core::state::MeasurementSpec model_;
  std::string base_frame_;
  bool use_tf_ = true;
  std::map<std::string, tf2::Quaternion> mounts_;
};

// nav_msgs/Odometry twist (any robot's wheel odometry or visual odometry) as a measurement of
// the velocity layout's states: model body_velocity (speed and yaw rate, default), speed or
// yaw_rate. (As the control input instead: control/type odometry.)
class OdometryTwistSensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override { return model_; }

 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    model_ = modelParam(pnh, "body_velocity", {"body_velocity", "speed", "yaw_rate"});
    listen(inputs, pnh.param("topic", "odometry/wheel"), 50, &OdometryTwistSensor::onOdometry);
  }

  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
    const auto m = bodyTwistFromOdometry(*msg);
    if (!m) {
      reject("bad twist");
      return;
    }
    using fusion_core::state::MeasurementKind;
    std::vector<int> rows{0, 1};
    if (model_.kind == MeasurementKind::kYawRate) rows = {1};
    if (model_.kind == MeasurementKind::kBodyVelocity &&
        model_.components == fusion_core::state::kBodySpeed) {
      rows = {0};
    }
    StateReading r;
    r.stamp = msg->header.stamp.toSec();
    r.z.resize(static_cast<Eigen::Index>(rows.size()));
    r.covariance.resize(r.z.size(), r.z.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      r.z(static_cast<Eigen::Index>(i)) = m->twist(rows[i]);
      for (std::size_t j = 0; j < rows.size(); ++j) {
        r.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            m->covariance(rows[i], rows[j]);
      }
    }
    deliver(r);
  }

  fusion_core::state::MeasurementSpec model_;
};

// sensor_msgs/NavSatFix -> the antenna's (east, north) in a local ENU frame, the map frame
// (REP-105): the datum is the first valid fix, or datum: [latitude_deg, longitude_deg,
// altitude_m]. The antenna's offset from base_link (lever_arm, m) enters the model. The
// fix's ENU covariance is the reading's when its type is not COVARIANCE_TYPE_UNKNOWN.
class NavSatFixSensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override { return model_; }

 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    model_ = fusion_core::state::parseMeasurementModel("gnss");
    const auto lever = numberListParam(pnh, "lever_arm", 2, false, {0.0, 0.0});
    model_.lever_arm = Eigen::Vector2d(lever[0], lever[1]);
    if (pnh.has("datum")) {
      const auto d = numberListParam(pnh, "datum", 3, true, {});
      if (!frame_.setDatum(fusion_core::state::GeodeticPoint{d[0], d[1], d[2]})) {
        throw std::runtime_error("parameter " + pnh.resolve("datum") +
                                 " is not a valid [latitude_deg, longitude_deg, altitude_m]");
      }
    }
    listen(inputs, pnh.param("topic", "gps/fix"), 20, &NavSatFixSensor::onFix);
  }

  void onFix(const sensor_msgs::NavSatFix::ConstPtr& msg) {
    if (msg->status.status < sensor_msgs::NavSatStatus::STATUS_FIX) {
      reject("no fix");
      return;
    }
    fusion_core::state::SensorReading g;
    const bool known =
        msg->position_covariance_type != sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
    const fusion_core::state::GeodeticPoint fix{msg->latitude, msg->longitude, msg->altitude};
    if (!fusion_core::state::gnssReading(frame_, fix,
                                         known ? msg->position_covariance.data() : nullptr, g)) {
      reject("bad fix");
      return;
    }
    StateReading r = readingOf(msg->header.stamp.toSec(), g.z);
    r.covariance = g.R;
    deliver(r);
  }

  fusion_core::state::MeasurementSpec model_;
  fusion_core::state::LocalEnuFrame frame_;
};

// Shared by the odometry sensors: a dead-reckoned pose anchored at the node's pose.
class AnchoredOdometrySensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override {
    return fusion_core::state::parseMeasurementModel("odometer");
  }
  void poseReset(const Eigen::Vector3d& pose) override {
    odometry_.reanchor(pose);
    anchored_ = true;
  }

 protected:
  void deliverPose(const ros::Time& stamp, const Eigen::Matrix3d* covariance) {
    if (!anchored_) poseReset(host().currentPose());  // the first reading is where we are
    StateReading r = readingOf(stamp.toSec(), odometry_.reading());
    if (covariance != nullptr) r.covariance = *covariance;
    deliver(r);
  }

  AnchoredOdometry odometry_;
  bool anchored_ = false;
};

// fusion_msgs/OdometryIncrement (the driver's encoders) integrated into the odometer's pose.
class OdometryIncrementSensor : public AnchoredOdometrySensor {
 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    listen(inputs, pnh.param("topic", "odometry/increment"), 50,
           &OdometryIncrementSensor::onIncrement);
  }

  void onIncrement(const fusion_msgs::OdometryIncrement::ConstPtr& msg) {
    if (!odometry_.add(*msg)) {
      reject("non-finite increment");
      return;
    }
    deliverPose(msg->header.stamp, nullptr);
  }
};

// nav_msgs/Odometry pose (any robot's wheel odometry) as the odometer's pose.
class OdometryPoseSensor : public AnchoredOdometrySensor {
 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    listen(inputs, pnh.param("topic", "odometry/wheel"), 50, &OdometryPoseSensor::onOdometry);
  }

  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
    const auto m = planarFromPose(msg->pose);
    if (!m) {
      reject("bad pose");
      return;
    }
    odometry_.setOdometryPose(m->pose);
    deliverPose(msg->header.stamp, &m->covariance);
  }
};

// geometry_msgs/PoseWithCovarianceStamped in the map frame (a localiser, a GNSS pose, a marker
// tracker): model pose (x, y, theta) or position (x, y).
class PoseSensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override { return model_; }

 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    model_ = modelParam(pnh, "pose", {"pose", "position"});
    map_frame_ = pnh.param("map_frame", "map");
    listen(inputs, pnh.param("topic", "pose_source"), 20, &PoseSensor::onPose);
  }

  void onPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
    if (msg->header.frame_id != map_frame_) {
      reject("wrong frame");
      return;
    }
    const auto m = planarFromPose(msg->pose);
    if (!m) {
      reject("bad pose");
      return;
    }
    const int dim = fusion_core::state::measurementDim(model_);
    StateReading r = readingOf(msg->header.stamp.toSec(), m->pose.head(dim));
    r.covariance = m->covariance.topLeftCorner(dim, dim);
    deliver(r);
  }

  fusion_core::state::MeasurementSpec model_;
  std::string map_frame_;
};

// fusion_msgs/BeaconRange (the beacon board: one range per receiver-emitter pair) collected
// into the four ranges of the thesis's beacon system; geometry from robot.yaml and the world's
// beacons.yaml.
class BeaconRangeSensor : public LogicalSensor {
 public:
  fusion_core::state::MeasurementSpec model() const override {
    auto spec = fusion_core::state::parseMeasurementModel("beacon_ranges");
    spec.beacons = geometry_;
    return spec;
  }

 private:
  void onInitialize(const ParamSource& pnh, SensorInputs& inputs) override {
    geometry_ = loadBeaconGeometry(requiredParam(pnh, "robot_description_file"),
                                   requiredParam(pnh, "beacons_file"));
    set_ = BeaconRangeSet(nonNegativeParam(pnh, "set_window", 0.1));
    listen(inputs, pnh.param("topic", "beacons/ranges"), 20, &BeaconRangeSensor::onRange);
  }

  void onRange(const fusion_msgs::BeaconRange::ConstPtr& msg) {
    Eigen::Vector4d ranges;
    double stamp = 0.0;
    switch (set_.add(*msg, &ranges, &stamp)) {
      case BeaconRangeSet::Outcome::kComplete: {
        StateReading r = readingOf(stamp, ranges);
        deliver(r);
        break;
      }
      case BeaconRangeSet::Outcome::kBadIndex:
        reject("unknown receiver or emitter");
        break;
      case BeaconRangeSet::Outcome::kBadRange:
        reject("bad range");
        break;
      case BeaconRangeSet::Outcome::kDroppedIncomplete:
        reject("incomplete set");
        break;
      case BeaconRangeSet::Outcome::kPending:
        break;
    }
  }

  fusion_core::state::BeaconGeometry geometry_;
  BeaconRangeSet set_{0.1};
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::ImuSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::OdometryTwistSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::NavSatFixSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::OdometryIncrementSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::OdometryPoseSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::PoseSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::BeaconRangeSensor, fusion_nodes::LogicalSensor)
