#include "robot_sim/sensors/imu_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot_sim/common/angles.h"

namespace robot_sim {
namespace {

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_LT((actual - expected).norm(), tol)
      << actual.transpose() << " vs " << expected.transpose();
}

TEST(ImuModel, TheMountRotatesTheBodyRateIntoTheSensorAxes) {
  // Upside down and turned left: body z is the sensor's -z, body x its +y.
  const Eigen::Quaterniond upside_down_left = mountRotation(kPi, 0.0, kPi / 2);
  expectNear(inMountAxes(upside_down_left, {0.0, 0.0, 0.7}), {0.0, 0.0, -0.7}, 1e-12);
  expectNear(inMountAxes(upside_down_left, {1.0, 0.0, 0.0}), {0.0, 1.0, 0.0}, 1e-12);
  // Pitched 90 degrees nose down: the body's up axis is the sensor's -x.
  expectNear(inMountAxes(mountRotation(0.0, kPi / 2, 0.0), {0.0, 0.0, 1.0}), {-1.0, 0.0, 0.0},
             1e-12);
  // Fixed axes x, y, z (URDF rpy): roll first, then pitch, then yaw.
  const Eigen::Quaterniond m = mountRotation(0.3, -0.2, 1.1);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((m.toRotationMatrix() - expected).norm(), 1e-12);
  const Eigen::Vector3d euler = m.toRotationMatrix().eulerAngles(2, 1, 0);
  EXPECT_NEAR(euler[0], 1.1, 1e-12);
  EXPECT_NEAR(euler[1], -0.2, 1e-12);
  EXPECT_NEAR(euler[2], 0.3, 1e-12);
}

ImuParameters noiseless() {
  ImuParameters p;
  p.gyro_noise_density = 0.0;
  p.roll_pitch_stddev = 0.0;
  p.yaw_stddev = 0.0;
  p.yaw_drift_rate = 0.0;
  return p;
}

TEST(ImuModel, WithoutNoiseItGivesTheTruthInTheMountFrame) {
  ImuParameters p = noiseless();
  p.gyro_bias = {0.01, -0.02, 0.03};
  ImuModel imu(p, 1);
  const ImuReading r = imu.read(2.0, 0.8, 0.5);
  EXPECT_DOUBLE_EQ(r.stamp, 2.0);
  expectNear(r.angular_velocity, Eigen::Vector3d(0.01, -0.02, -0.5 + 0.03), 1e-12);
  // World -> imu = world -> base (yaw only) then base -> imu.
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())) * imu.mount();
  EXPECT_NEAR(r.orientation.angularDistance(expected), 0.0, 1e-12);
  // Rotating the reading back through the mount gives the body rate.
  EXPECT_NEAR((imu.mount() * (r.angular_velocity - p.gyro_bias)).z(), 0.5, 1e-12);
}

TEST(ImuModel, TheYawDriftsAtItsRate) {
  ImuParameters p = noiseless();
  p.yaw_drift_rate = 0.001;
  ImuModel imu(p, 1);
  const ImuReading r = imu.read(100.0, 0.0, 0.0);
  // The base's yaw from the reading: orientation * mount^-1.
  const Eigen::Quaterniond base = r.orientation * imu.mount().conjugate();
  EXPECT_NEAR(Eigen::AngleAxisd(base).angle(), 0.1, 1e-9);
  EXPECT_NEAR(std::abs(Eigen::AngleAxisd(base).axis().z()), 1.0, 1e-9);
}

TEST(ImuModel, TheGyroNoiseHasItsDensityAndIsReproducible) {
  ImuParameters p;  // the defaults: noise density, bias
  p.gyro_bias = {0.0, 0.0, 0.002};
  ImuModel imu(p, 7), same(p, 7), other(p, 8);
  EXPECT_NEAR(imu.gyroStddev(), p.gyro_noise_density * 10.0, 1e-15);  // sqrt(100 Hz)
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), squares = Eigen::Vector3d::Zero();
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    const ImuReading r = imu.read(i * 0.01, 0.0, 0.0);
    const ImuReading s = same.read(i * 0.01, 0.0, 0.0);
    EXPECT_EQ(r.angular_velocity, s.angular_velocity);
    differs |= other.read(i * 0.01, 0.0, 0.0).angular_velocity != r.angular_velocity;
    const Eigen::Vector3d e = r.angular_velocity - p.gyro_bias;
    sum += e;
    squares += e.cwiseProduct(e);
  }
  EXPECT_TRUE(differs);
  const double sigma = imu.gyroStddev();
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sum[a] / n, 0.0, 4 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(squares[a] / n), sigma, 0.03 * sigma);
  }
}

}  // namespace
}  // namespace robot_sim
