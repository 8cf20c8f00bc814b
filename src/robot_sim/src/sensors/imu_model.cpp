#include "robot_sim/sensors/imu_model.h"

#include <cmath>

namespace robot_sim {

Eigen::Quaterniond mountRotation(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

ImuModel::ImuModel(const ImuParameters& parameters, uint64_t seed)
    : parameters_(parameters),
      mount_(mountRotation(parameters.roll, parameters.pitch, parameters.yaw)),
      random_(seed, "imu") {}

double ImuModel::gyroStddev() const {
  return parameters_.gyro_noise_density * std::sqrt(parameters_.rate);
}

ImuReading ImuModel::read(double t, double yaw, double yaw_rate) {
  const ImuParameters& p = parameters_;
  ImuReading r;
  r.stamp = t;
  r.gyro_stddev = gyroStddev();
  r.roll_pitch_stddev = p.roll_pitch_stddev;
  r.yaw_stddev = p.yaw_stddev;
  // Errors about the world's fixed axes, as REP-145's orientation covariance reads them.
  const double roll_error = random_.gaussian(p.roll_pitch_stddev);
  const double pitch_error = random_.gaussian(p.roll_pitch_stddev);
  const double yaw_error = p.yaw_drift_rate * t + random_.gaussian(p.yaw_stddev);
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  r.orientation = (mountRotation(roll_error, pitch_error, yaw_error) * truth * mount_).normalized();
  r.angular_velocity = inMountAxes(mount_, Eigen::Vector3d(0.0, 0.0, yaw_rate)) + p.gyro_bias;
  for (int i = 0; i < 3; ++i) r.angular_velocity[i] += random_.gaussian(r.gyro_stddev);
  return r;
}

}  // namespace robot_sim
