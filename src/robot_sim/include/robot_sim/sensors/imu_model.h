#pragma once
// A generic strapdown IMU with a gyro and an attitude filter (an AHRS), as a robot that is not
// the thesis's carries: it is mounted at any roll, pitch and yaw in base_link. It gives
// - the orientation of its own frame in the world (REP-145): the robot's true attitude (the
//   floor is flat: yaw only) composed with the mount, with white noise on each axis and a yaw
//   that drifts at a constant rate (an AHRS without a magnetometer);
// - the angular velocity in its own axes: the true body rate rotated into the mount frame,
//   plus a constant bias and white noise of a given density.
// No accelerometer model: sensor_msgs/Imu's linear_acceleration is "not given" (REP-145).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "robot_sim/common/random_stream.h"

namespace robot_sim {

struct ImuParameters {
  bool enabled = false;
  std::string frame = "imu_link";           // the frame prefix is prepended
  double rate = 100.0;                      // Hz
  double phase = 0.005;                     // s, instant of the first reading
  Eigen::Vector3d position{0.0, 0.0, 0.2};  // m, imu_link's origin in base_link
  double roll = 3.14159265358979323846;     // rad, the mount (fixed axes x, y, z: as URDF rpy)
  double pitch = 0.0;
  double yaw = 3.14159265358979323846 / 2;
  double gyro_noise_density = 1.745e-4;           // rad/s/sqrt(Hz)
  Eigen::Vector3d gyro_bias{0.0, 0.0, 8.727e-4};  // rad/s, in imu_link's axes
  double roll_pitch_stddev = 0.00873;             // rad, white, per reading
  double yaw_stddev = 0.01745;                    // rad, white, per reading
  double yaw_drift_rate = 8.727e-5;               // rad/s, constant (0.005 deg/s)
};

// Rotation of the mounted frame in its parent: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond mountRotation(double roll, double pitch, double yaw);
// A body angular velocity as the mounted sensor measures it (its own axes).
inline Eigen::Vector3d inMountAxes(const Eigen::Quaterniond& mount, const Eigen::Vector3d& body) {
  return mount.conjugate() * body;
}

struct ImuReading {
  double stamp = 0.0;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // imu frame in the world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // rad/s, imu axes
  double gyro_stddev = 0.0;                                         // rad/s, per axis
  double roll_pitch_stddev = 0.0, yaw_stddev = 0.0;                 // rad, the white part
};

class ImuModel {
 public:
  ImuModel(const ImuParameters& parameters, uint64_t seed);

  // The white noise of one gyro reading: density x sqrt(rate) (the density integrated over
  // the sampling bandwidth, as a discrete-time simulation draws it).
  double gyroStddev() const;
  const Eigen::Quaterniond& mount() const { return mount_; }
  const ImuParameters& parameters() const { return parameters_; }

  // A reading at time t of a robot with true yaw (rad) and yaw rate (rad/s) on a flat floor.
  ImuReading read(double t, double yaw, double yaw_rate);

 private:
  ImuParameters parameters_;
  Eigen::Quaterniond mount_;
  RandomStream random_;
};

}  // namespace robot_sim
