#include "fusion_nodes/state/reading_conversions.h"

#include <fusion_core/state/state_types.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fusion_nodes/planar_pose_conversions.h"

namespace fusion_nodes {
using fusion_core::state::wrapAngle;

Eigen::Vector3d composePoses(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a.z());
  const double s = std::sin(a.z());
  return {a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(), wrapAngle(a.z() + b.z())};
}

Eigen::Vector3d invertPose(const Eigen::Vector3d& a) {
  const double c = std::cos(a.z());
  const double s = std::sin(a.z());
  return {-c * a.x() - s * a.y(), s * a.x() - c * a.y(), wrapAngle(-a.z())};
}

std::optional<double> baseYawFromImu(const sensor_msgs::Imu& imu, const tf2::Quaternion& mount) {
  if (imu.orientation_covariance[0] == -1.0) return std::nullopt;
  const auto& o = imu.orientation;
  const tf2::Quaternion q_sensor(o.x, o.y, o.z, o.w);
  const double norm = q_sensor.length();
  if (!std::isfinite(norm) || std::fabs(norm - 1.0) > 1e-3) return std::nullopt;
  // world->base = world->sensor * (base->sensor)^-1.
  const tf2::Quaternion q_base = q_sensor.normalized() * mount.inverse();
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  tf2::Matrix3x3(q_base).getRPY(roll, pitch, yaw);
  return wrapAngle(yaw);
}

double imuYawVariance(const sensor_msgs::Imu& imu) {
  const double v = imu.orientation_covariance[8];
  return imu.orientation_covariance[0] == -1.0 || !(v > 0.0) ? std::nan("") : v;
}

std::optional<YawRateMeasurement> baseYawRateFromImu(const sensor_msgs::Imu& imu,
                                                     const tf2::Quaternion& mount) {
  if (imu.angular_velocity_covariance[0] == -1.0) return std::nullopt;
  const tf2::Vector3 w_sensor(imu.angular_velocity.x, imu.angular_velocity.y,
                              imu.angular_velocity.z);
  if (!std::isfinite(w_sensor.length())) return std::nullopt;
  // base_link -> sensor rotation M: w_base = M w_sensor; its covariance M C M^T, row z.
  const tf2::Matrix3x3 M(mount);
  const tf2::Vector3 w_base = M * w_sensor;
  double variance = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      variance += M[2][i] * imu.angular_velocity_covariance[i * 3 + j] * M[2][j];
    }
  }
  YawRateMeasurement m;
  m.rate = w_base.z();
  m.variance = variance > 0.0 && std::isfinite(variance) ? variance : std::nan("");
  return m;
}

std::optional<BodyTwistMeasurement> bodyTwistFromOdometry(const nav_msgs::Odometry& odometry) {
  const auto& t = odometry.twist;
  BodyTwistMeasurement m;
  m.twist = Eigen::Vector2d(t.twist.linear.x, t.twist.angular.z);
  constexpr int kIndex[2] = {0, 5};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) m.covariance(r, c) = t.covariance[kIndex[r] * 6 + kIndex[c]];
  }
  if (!m.twist.allFinite() || !m.covariance.allFinite()) return std::nullopt;
  return m;
}

std::optional<PlanarMeasurement> planarFromPose(const geometry_msgs::PoseWithCovariance& pose) {
  const auto& p = pose.pose;
  const double norm =
      std::sqrt(p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y +
                p.orientation.z * p.orientation.z + p.orientation.w * p.orientation.w);
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) ||
      std::fabs(norm - 1.0) > 1e-3) {
    return std::nullopt;
  }
  PlanarMeasurement m;
  m.pose = Eigen::Vector3d(p.position.x, p.position.y, yawOf(p.orientation));
  constexpr int kIndex[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.covariance(r, c) = pose.covariance[kIndex[r] * 6 + kIndex[c]];
  }
  if (!m.covariance.allFinite()) return std::nullopt;
  return m;
}

bool AnchoredOdometry::add(const fusion_msgs::OdometryIncrement& increment) {
  const Eigen::Vector3d step(increment.dx, increment.dy, increment.dtheta);
  if (!step.allFinite()) return false;
  odom_ = composePoses(odom_, step);
  return true;
}

BeaconRangeSet::Outcome BeaconRangeSet::add(const fusion_msgs::BeaconRange& range,
                                            Eigen::Vector4d* ranges, double* stamp) {
  if (range.receiver > 1 || range.emitter > 1) return Outcome::kBadIndex;
  if (!(range.range > 0.0) || !std::isfinite(range.range)) return Outcome::kBadRange;
  const double t = range.header.stamp.toSec();
  Outcome outcome = Outcome::kPending;
  const int row = 2 * range.receiver + range.emitter;
  if (count_ > 0 && (t > first_ + window_ || t < first_ - window_ || have_[row])) {
    outcome = Outcome::kDroppedIncomplete;
    count_ = 0;
    have_.fill(false);
  }
  if (count_ == 0) {
    first_ = t;
    latest_ = t;
  }
  have_[row] = true;
  ranges_(row) = range.range;
  latest_ = std::max(latest_, t);
  if (++count_ == 4) {
    *ranges = ranges_;
    *stamp = latest_;
    count_ = 0;
    have_.fill(false);
    return Outcome::kComplete;
  }
  return outcome;
}

namespace {

std::vector<Eigen::Vector3d> points(const YAML::Node& list, const std::string& file,
                                    const std::string& key) {
  if (!list || !list.IsSequence() || list.size() != 2) {
    throw std::runtime_error(file + ": " + key + " must list exactly two entries");
  }
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : list) {
    try {
      out.emplace_back(p["x"].as<double>(), p["y"].as<double>(), p["z"].as<double>());
    } catch (const YAML::Exception&) {
      throw std::runtime_error(file + ": every entry of " + key + " needs numbers x, y, z");
    }
  }
  return out;
}

YAML::Node loadYaml(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("cannot read " + file + ": " + e.what());
  }
}

}  // namespace

fusion_core::state::BeaconGeometry loadBeaconGeometry(const std::string& robot_yaml,
                                                      const std::string& beacons_yaml) {
  const YAML::Node robot = loadYaml(robot_yaml);
  const YAML::Node world = loadYaml(beacons_yaml);
  const auto receivers =
      points(robot["beacon_receivers"] ? robot["beacon_receivers"]["units"] : YAML::Node(),
             robot_yaml, "beacon_receivers.units");
  const auto emitters = points(world["emitters"], beacons_yaml, "emitters");
  if (world["frame"] && world["frame"].as<std::string>() != "map") {
    throw std::runtime_error(beacons_yaml + ": emitters must be given in frame map");
  }
  // fusion_core's model has one height for every pair (planar state, 3-D ranges).
  const double height = emitters[0].z() - receivers[0].z();
  for (const auto& e : emitters) {
    for (const auto& r : receivers) {
      if (std::fabs(e.z() - r.z() - height) > 0.01) {
        throw std::runtime_error(beacons_yaml + ", " + robot_yaml +
                                 ": every emitter must be at one height above every receiver "
                                 "(within 1 cm)");
      }
    }
  }
  fusion_core::state::BeaconGeometry g;
  for (int i = 0; i < 2; ++i) {
    g.receivers[i] = receivers[i].head<2>();
    g.emitters[i] = emitters[i].head<2>();
  }
  g.height = height;
  return g;
}

std::optional<fusion_core::state::Control> controlFromIncrement(
    const fusion_msgs::OdometryIncrement& increment) {
  const double dt = (increment.header.stamp - increment.start).toSec();
  if (!(dt > 0.0) || !std::isfinite(increment.distance) || !std::isfinite(increment.dtheta)) {
    return std::nullopt;
  }
  return fusion_core::state::Control{increment.distance / dt, increment.dtheta / dt};
}

std::optional<fusion_core::state::Control> controlFromTwist(const geometry_msgs::Twist& twist) {
  if (!std::isfinite(twist.linear.x) || !std::isfinite(twist.angular.z)) return std::nullopt;
  return fusion_core::state::Control{twist.linear.x, twist.angular.z};
}

}  // namespace fusion_nodes
