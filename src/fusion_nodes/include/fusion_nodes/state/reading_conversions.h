#pragma once
// Message -> measurement conversions of the state logical sensors and of the control input,
// one small function or class per message type, so that a new message type is one more
// converter (tested in reading_conversions_test.cpp). No node handles, no subscriptions.

#include <fusion_core/state/observation_models.h>
#include <fusion_core/state/vehicle_model.h>
#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <tf2/LinearMath/Quaternion.h>

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace fusion_nodes {

// Planar pose composition a (+) b and inverse, (x, y, theta), theta wrapped to (-pi, pi].
Eigen::Vector3d composePoses(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
Eigen::Vector3d invertPose(const Eigen::Vector3d& a);

// Yaw of the robot from an IMU's orientation, with the IMU mounted at rotation `mount` in
// base_link (base_link -> imu frame, e.g. from tf). Nothing if the message has no orientation
// (REP-145: orientation_covariance[0] == -1) or it is not a unit quaternion.
std::optional<double> baseYawFromImu(const sensor_msgs::Imu& imu, const tf2::Quaternion& mount);
// The yaw variance of an IMU's orientation covariance (rad^2), NaN if it gives none.
double imuYawVariance(const sensor_msgs::Imu& imu);

// Yaw rate of the robot (rad/s, about base_link's z) from an IMU's angular velocity, rotated
// from the IMU's mount into base_link, with its variance (NaN if the message gives none).
// Nothing if the message has no angular velocity (angular_velocity_covariance[0] == -1) or it
// is not finite.
struct YawRateMeasurement {
  double rate = 0.0;
  double variance = 0.0;
};
std::optional<YawRateMeasurement> baseYawRateFromImu(const sensor_msgs::Imu& imu,
                                                     const tf2::Quaternion& mount);

// Forward speed (twist.linear.x, m/s) and yaw rate (twist.angular.z, rad/s) of a
// nav_msgs/Odometry twist (in its child frame, the robot's base) with their 2x2 covariance
// (rows 0 and 5 of the message's 6x6). Nothing if not finite.
struct BodyTwistMeasurement {
  Eigen::Vector2d twist = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};
std::optional<BodyTwistMeasurement> bodyTwistFromOdometry(const nav_msgs::Odometry& odometry);

// (x, y, theta) and its 3x3 covariance from a pose message (z, roll, pitch ignored).
struct PlanarMeasurement {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};
std::optional<PlanarMeasurement> planarFromPose(const geometry_msgs::PoseWithCovariance& pose);

// Dead reckoning from the driver's odometry increments (fusion_msgs/OdometryIncrement), anchored
// in the map: the odometer's reading is anchor (+) (the pose integrated since the start), with
// the anchor set so that the reading equals the robot's pose when it is (re)set.
class AnchoredOdometry {
 public:
  explicit AnchoredOdometry(const Eigen::Vector3d& start = Eigen::Vector3d::Zero())
      : anchor_(start) {}
  // False for a non-finite increment (not integrated).
  bool add(const fusion_msgs::OdometryIncrement& increment);
  // Integrates a pose given directly in the odometry frame (nav_msgs/Odometry).
  void setOdometryPose(const Eigen::Vector3d& odom_pose) { odom_ = odom_pose; }
  // From now on the reading is `pose`.
  void reanchor(const Eigen::Vector3d& pose) { anchor_ = composePoses(pose, invertPose(odom_)); }
  Eigen::Vector3d reading() const { return composePoses(anchor_, odom_); }
  const Eigen::Vector3d& odometryPose() const { return odom_; }

 private:
  Eigen::Vector3d anchor_;
  Eigen::Vector3d odom_ = Eigen::Vector3d::Zero();
};

// Collects the beacon board's ranges (one message per receiver-emitter pair) into the four
// ranges of one measurement (row 2 * receiver + emitter, as fusion_core's
// BeaconRangeObservation): a set is complete when all four arrived within `window` seconds of
// its first one; a set still incomplete when a range of a later one arrives is dropped.
class BeaconRangeSet {
 public:
  enum class Outcome { kPending, kComplete, kBadIndex, kBadRange, kDroppedIncomplete };
  explicit BeaconRangeSet(double window) : window_(window) {}
  // On kComplete, *ranges and *stamp (the latest of the four) hold the set. kDroppedIncomplete:
  // the previous set was dropped and this range starts a new one.
  Outcome add(const fusion_msgs::BeaconRange& range, Eigen::Vector4d* ranges, double* stamp);

 private:
  double window_;
  double first_ = 0.0;
  double latest_ = 0.0;
  std::array<bool, 4> have_{};
  Eigen::Vector4d ranges_ = Eigen::Vector4d::Zero();
  int count_ = 0;
};

// The thesis robot's beacon geometry from the robot description (robot.yaml
// beacon_receivers.units, in order: the BeaconRange receiver index) and the world's beacons
// file (emitters, in order: the emitter index). Throws std::runtime_error naming the file.
fusion_core::state::BeaconGeometry loadBeaconGeometry(const std::string& robot_yaml,
                                                      const std::string& beacons_yaml);

// Control input u = (V, omega) of the thesis's vehicle model from the driver's odometry
// increment (mean speed over the interval), from a twist (nav_msgs/Odometry, cmd_vel).
std::optional<fusion_core::state::Control> controlFromIncrement(
    const fusion_msgs::OdometryIncrement& increment);
std::optional<fusion_core::state::Control> controlFromTwist(const geometry_msgs::Twist& twist);

}  // namespace fusion_nodes
