#pragma once
// A bag of a generic robot's standard messages from a known trajectory, for the offline
// tool's tests and benchmark: nav_msgs/Odometry twist (/odometry/wheel), sensor_msgs/Imu
// angular velocity from an IMU mounted upside down and turned (/imu/data, frame imu_link, its
// mount on /tf_static) and, optionally, sensor_msgs/NavSatFix (/gps/fix) in the ENU frame of
// config/generic_robot_nodes.yaml's datum. Gaussian noise from a seeded generator.

#include <cstdint>
#include <string>
#include <vector>

namespace fusion_nodes {

struct SyntheticBagSpec {
  double start = 1000.0;         // s, bag time of the first message
  double duration = 20.0;        // s
  double odometry_rate = 50.0;   // Hz
  double imu_rate = 100.0;       // Hz
  double gnss_rate = 0.0;        // Hz, 0: no /gps/fix
  double speed_sigma = 0.02;     // m/s, odometry noise
  double yaw_rate_sigma = 0.01;  // rad/s, odometry noise
  double gyro_sigma = 0.003;     // rad/s
  double gnss_sigma = 0.3;       // m, per axis
  // Systematic odometry errors: a wrong wheel radius (speed scale) and a yaw-rate bias.
  double speed_scale = 1.0;
  double yaw_rate_bias = 0.0;  // rad/s
  std::uint32_t seed = 1;
};

struct TruthPose {
  double t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
};

// The robot's true path: speed 0.4 + 0.1 sin(0.3 t) m/s, yaw rate 0.3 sin(0.2 t) rad/s from
// (0, 0, 0), sampled every `step` s from spec.start.
class SyntheticTrajectory {
 public:
  static constexpr double kStep = 0.001;  // s
  explicit SyntheticTrajectory(const SyntheticBagSpec& spec);
  // The true pose at bag time t (nearest sample).
  TruthPose at(double t) const;
  static double speed(double elapsed);
  static double yawRate(double elapsed);

 private:
  double start_;
  std::vector<TruthPose> poses_;
};

// Writes the bag; returns the number of messages written. Throws rosbag::BagException.
std::uint64_t writeSyntheticBag(const std::string& path, const SyntheticBagSpec& spec,
                                const SyntheticTrajectory& truth);

}  // namespace fusion_nodes
