#include "synthetic_bag.h"

#include <fusion_core/state/local_enu_frame.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Vector3.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fusion_nodes {

double SyntheticTrajectory::speed(double elapsed) { return 0.4 + 0.1 * std::sin(0.3 * elapsed); }
double SyntheticTrajectory::yawRate(double elapsed) { return 0.3 * std::sin(0.2 * elapsed); }

SyntheticTrajectory::SyntheticTrajectory(const SyntheticBagSpec& spec) : start_(spec.start) {
  const auto n = static_cast<std::size_t>(std::ceil(spec.duration / kStep)) + 2;
  poses_.resize(n);
  TruthPose p{spec.start, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    poses_[i] = p;
    const double e = static_cast<double>(i) * kStep;
    // Midpoint rule: exact enough at 1 ms (errors of micrometres over minutes).
    const double yaw_mid = p.yaw + 0.5 * kStep * yawRate(e);
    const double v = speed(e + 0.5 * kStep);
    p.x += kStep * v * std::cos(yaw_mid);
    p.y += kStep * v * std::sin(yaw_mid);
    p.yaw += kStep * yawRate(e + 0.5 * kStep);
    p.t = spec.start + static_cast<double>(i + 1) * kStep;
  }
}

TruthPose SyntheticTrajectory::at(double t) const {
  const double k = std::round((t - start_) / kStep);
  const auto i =
      static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(poses_.size() - 1)));
  return poses_[i];
}

std::uint64_t writeSyntheticBag(const std::string& path, const SyntheticBagSpec& spec,
                                const SyntheticTrajectory& truth) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uint64_t written = 0;

  // The IMU's mount: upside down (roll pi) and turned a quarter (yaw pi/2).
  tf2::Quaternion mount;
  mount.setRPY(M_PI, 0.0, M_PI / 2.0);
  tf2_msgs::TFMessage statics;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(spec.start);
  t.header.frame_id = "base_link";
  t.child_frame_id = "imu_link";
  t.transform.rotation.x = mount.x();
  t.transform.rotation.y = mount.y();
  t.transform.rotation.z = mount.z();
  t.transform.rotation.w = mount.w();
  statics.transforms.push_back(t);
  bag.write("/tf_static", ros::Time(spec.start), statics);
  ++written;

  fusion_core::state::LocalEnuFrame enu(fusion_core::state::GeodeticPoint{40.4509, -3.7275, 650.0});
  // Every sensor's next sample index; messages are written in time order.
  struct Stream {
    double period;
    std::uint64_t k;
  };
  Stream odom{1.0 / spec.odometry_rate, 1}, imu{1.0 / spec.imu_rate, 1},
      gnss{spec.gnss_rate > 0.0 ? 1.0 / spec.gnss_rate : 0.0, 1};
  const auto next = [&spec](const Stream& s) {
    return s.period > 0.0 ? spec.start + static_cast<double>(s.k) * s.period
                          : std::numeric_limits<double>::infinity();
  };
  const double end = spec.start + spec.duration;
  for (;;) {
    const double to = next(odom), ti = next(imu), tg = next(gnss);
    const double tn = std::min({to, ti, tg});
    if (tn > end) break;
    const ros::Time stamp(tn);
    const double elapsed = tn - spec.start;
    if (tn == to) {
      nav_msgs::Odometry m;
      m.header.stamp = stamp;
      m.header.frame_id = "odom";
      m.child_frame_id = "base_link";
      m.pose.pose.orientation.w = 1.0;
      m.pose.covariance[0] = m.pose.covariance[7] = m.pose.covariance[35] = 1e6;
      m.twist.twist.linear.x =
          spec.speed_scale * SyntheticTrajectory::speed(elapsed) + spec.speed_sigma * unit(rng);
      m.twist.twist.angular.z = SyntheticTrajectory::yawRate(elapsed) + spec.yaw_rate_bias +
                                spec.yaw_rate_sigma * unit(rng);
      m.twist.covariance[0] = spec.speed_sigma * spec.speed_sigma;
      m.twist.covariance[35] = spec.yaw_rate_sigma * spec.yaw_rate_sigma;
      for (int i : {7, 14, 21, 28}) m.twist.covariance[i] = 1e6;
      bag.write("/odometry/wheel", stamp, m);
      ++odom.k;
    } else if (tn == ti) {
      sensor_msgs::Imu m;
      m.header.stamp = stamp;
      m.header.frame_id = "imu_link";
      m.orientation_covariance[0] = -1.0;  // no orientation (REP-145)
      const tf2::Vector3 w_base(
          0.0, 0.0, SyntheticTrajectory::yawRate(elapsed) + spec.gyro_sigma * unit(rng));
      const tf2::Vector3 w_imu = tf2::quatRotate(mount.inverse(), w_base);
      m.angular_velocity.x = w_imu.x();
      m.angular_velocity.y = w_imu.y();
      m.angular_velocity.z = w_imu.z();
      for (int i : {0, 4, 8}) m.angular_velocity_covariance[i] = spec.gyro_sigma * spec.gyro_sigma;
      m.linear_acceleration_covariance[0] = -1.0;
      bag.write("/imu/data", stamp, m);
      ++imu.k;
    } else {
      const TruthPose p = truth.at(tn);
      const Eigen::Vector3d e(p.x + spec.gnss_sigma * unit(rng), p.y + spec.gnss_sigma * unit(rng),
                              0.0);
      fusion_core::state::GeodeticPoint g;
      enu.toGeodetic(e, g);
      sensor_msgs::NavSatFix m;
      m.header.stamp = stamp;
      m.header.frame_id = "gps";
      m.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
      m.latitude = g.latitude;
      m.longitude = g.longitude;
      m.altitude = g.altitude;
      m.position_covariance[0] = m.position_covariance[4] = spec.gnss_sigma * spec.gnss_sigma;
      m.position_covariance[8] = 1.0;
      m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
      bag.write("/gps/fix", stamp, m);
      ++gnss.k;
    }
    ++written;
  }
  bag.close();
  return written;
}

}  // namespace fusion_nodes
