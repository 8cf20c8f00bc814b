// The state logical sensors (pluginlib, state_sensor_plugins.xml): each subscribes to one
// message type, converts it with reading_conversions.h and delivers readings of one
// measurement model. Parameters under the node's ~sensor namespace
// (config/state_fusion_nodes.yaml).
#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2/LinearMath/Quaternion.h>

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

MeasurementModel modelParam(const ros::NodeHandle& pnh, const std::string& fallback,
                            std::initializer_list<MeasurementModel> allowed) {
  const std::string name = pnh.param<std::string>("model", fallback);
  MeasurementModel m;
  try {
    m = parseMeasurementModel(name);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("parameter " + pnh.resolveName("model") + ": " + e.what());
  }
  for (MeasurementModel a : allowed) {
    if (a == m) return m;
  }
  throw std::runtime_error("parameter " + pnh.resolveName("model") + ": '" + name +
                           "' is not a model this sensor's messages give");
}

}  // namespace

// sensor_msgs/Imu orientation -> the robot's yaw (compass: the lagged heading theta_c, or yaw),
// through tf when the IMU is mounted rotated (base_frame -> the message's frame).
class ImuYawSensor : public LogicalSensor {
 public:
  MeasurementModel model() const override { return model_; }

 private:
  void onInitialize(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    model_ = modelParam(pnh, "compass", {MeasurementModel::kCompass, MeasurementModel::kYaw});
    base_frame_ = pnh.param<std::string>("base_frame", "base_link");
    use_tf_ = pnh.param("use_tf", true);
    sub_ = nh.subscribe(robotTopic(nh, pnh.param<std::string>("topic", "compass/imu")), 20,
                        &ImuYawSensor::onImu, this);
  }

  void onImu(const sensor_msgs::Imu::ConstPtr& msg) {
    tf2::Quaternion mount = tf2::Quaternion::getIdentity();
    if (use_tf_ && !msg->header.frame_id.empty() && msg->header.frame_id != base_frame_) {
      const auto it = mounts_.find(msg->header.frame_id);
      if (it != mounts_.end()) {
        mount = it->second;
      } else {
        try {
          const auto t =
              host().tfBuffer().lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0));
          const auto& q = t.transform.rotation;
          mount = tf2::Quaternion(q.x, q.y, q.z, q.w);
          mounts_[msg->header.frame_id] = mount;  // a mount is static
        } catch (const std::exception&) {
          reject("no transform");
          return;
        }
      }
    }
    const auto yaw = baseYawFromImu(*msg, mount);
    if (!yaw) {
      reject("no orientation");
      return;
    }
    StateReading r = readingOf(msg->header.stamp.toSec(), Eigen::VectorXd::Constant(1, *yaw));
    const double variance = imuYawVariance(*msg);
    if (std::isfinite(variance)) r.covariance = Eigen::MatrixXd::Constant(1, 1, variance);
    deliver(r);
  }

  MeasurementModel model_ = MeasurementModel::kCompass;
  std::string base_frame_;
  bool use_tf_ = true;
  std::map<std::string, tf2::Quaternion> mounts_;
  ros::Subscriber sub_;
};

// Shared by the odometry sensors: a dead-reckoned pose anchored at the node's pose.
class AnchoredOdometrySensor : public LogicalSensor {
 public:
  MeasurementModel model() const override { return MeasurementModel::kOdometer; }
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
  void onInitialize(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    sub_ = nh.subscribe(robotTopic(nh, pnh.param<std::string>("topic", "odometry/increment")), 50,
                        &OdometryIncrementSensor::onIncrement, this);
  }

  void onIncrement(const fusion_msgs::OdometryIncrement::ConstPtr& msg) {
    if (!odometry_.add(*msg)) {
      reject("non-finite increment");
      return;
    }
    deliverPose(msg->header.stamp, nullptr);
  }

  ros::Subscriber sub_;
};

// nav_msgs/Odometry pose (any robot's wheel odometry) as the odometer's pose.
class OdometryPoseSensor : public AnchoredOdometrySensor {
 private:
  void onInitialize(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    sub_ = nh.subscribe(robotTopic(nh, pnh.param<std::string>("topic", "odometry/wheel")), 50,
                        &OdometryPoseSensor::onOdometry, this);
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

  ros::Subscriber sub_;
};

// geometry_msgs/PoseWithCovarianceStamped in the map frame (a localiser, a GNSS pose, a marker
// tracker): model pose (x, y, theta) or position (x, y).
class PoseSensor : public LogicalSensor {
 public:
  MeasurementModel model() const override { return model_; }

 private:
  void onInitialize(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    model_ = modelParam(pnh, "pose", {MeasurementModel::kPose, MeasurementModel::kPosition});
    map_frame_ = pnh.param<std::string>("map_frame", "map");
    sub_ = nh.subscribe(robotTopic(nh, pnh.param<std::string>("topic", "pose_source")), 20,
                        &PoseSensor::onPose, this);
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
    const int dim = measurementDim(model_);
    StateReading r = readingOf(msg->header.stamp.toSec(), m->pose.head(dim));
    r.covariance = m->covariance.topLeftCorner(dim, dim);
    deliver(r);
  }

  MeasurementModel model_ = MeasurementModel::kPose;
  std::string map_frame_;
  ros::Subscriber sub_;
};

// fusion_msgs/BeaconRange (the beacon board: one range per receiver-emitter pair) collected
// into the four ranges of the thesis's beacon system; geometry from robot.yaml and the world's
// beacons.yaml.
class BeaconRangeSensor : public LogicalSensor {
 public:
  MeasurementModel model() const override { return MeasurementModel::kBeaconRanges; }
  fusion_core::state::BeaconGeometry beaconGeometry() const override { return geometry_; }

 private:
  void onInitialize(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    geometry_ = loadBeaconGeometry(requiredParam(pnh, "robot_description_file"),
                                   requiredParam(pnh, "beacons_file"));
    set_ = BeaconRangeSet(nonNegativeParam(pnh, "set_window", 0.1));
    sub_ = nh.subscribe(robotTopic(nh, pnh.param<std::string>("topic", "beacons/ranges")), 20,
                        &BeaconRangeSensor::onRange, this);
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
  ros::Subscriber sub_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::ImuYawSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::OdometryIncrementSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::OdometryPoseSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::PoseSensor, fusion_nodes::LogicalSensor)
PLUGINLIB_EXPORT_CLASS(fusion_nodes::BeaconRangeSensor, fusion_nodes::LogicalSensor)
