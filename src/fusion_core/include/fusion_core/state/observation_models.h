#pragma once
// Observation models z = h(x) + v of the logical position sensors (thesis 3.5.1). Each model
// gives h(x) and its Jacobian H at x for any state layout; the thesis's three sensors are
// linear (H inferred in the digest, 9), the beacon ranges and bearings are nonlinear and go
// through the filter as first-class models (linearised pseudo-measurements for the peers).
//
// Every model exposes:
//   static constexpr int M;                 measurement dimension
//   static constexpr unsigned kAngularRows; rows that are angles (wrapped to (-pi, pi])
//   void evaluate(x, h, H) const;

#include "fusion_core/state/state_layout.h"
#include "fusion_core/state/state_types.h"

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace fusion_core {
namespace state {

template <int M>
using Measurement = Eigen::Matrix<double, M, 1>;
template <int M, int N>
using Jacobian = Eigen::Matrix<double, M, N>;

// Magnetic compass: z = theta_c (the lagged heading) when the layout has the lag state,
// otherwise z = theta. H_c = [0 0 0 1 (0 0)].
template <typename Layout>
struct CompassObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 1;
  static constexpr unsigned kAngularRows = 1u;
  static constexpr int kColumn = Layout::kCompassLag >= 0 ? Layout::kCompassLag : kTheta;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    h(0) = x(kColumn);
    H.setZero();
    H(0, kColumn) = 1.0;
  }
};

// Odometer: integrated pose with random-walk position bias, z = (x + x_e, y + y_e, theta).
// Without bias states in the layout it reduces to z = (x, y, theta).
template <typename Layout>
struct OdometerObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 3;
  static constexpr unsigned kAngularRows = 1u << 2;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    h = x.template head<3>();
    H.setZero();
    H.template leftCols<3>().setIdentity();
    if constexpr (Layout::kBiasX >= 0) {
      h(0) += x(Layout::kBiasX);
      h(1) += x(Layout::kBiasY);
      H(0, Layout::kBiasX) = 1.0;
      H(1, Layout::kBiasY) = 1.0;
    }
  }
};

// Components of a planar pose reading (bit mask): any non-empty subset of (x, y, yaw), in
// that order in z. A geometry_msgs/PoseWithCovarianceStamped, the pose of a nav_msgs/Odometry
// or an IMU's orientation (yaw only) is one of these.
enum PoseComponents : unsigned { kPoseX = 1u, kPoseY = 2u, kPoseYaw = 4u, kPoseXYYaw = 7u };

constexpr int countBits(unsigned mask) {
  return mask == 0u ? 0 : int(mask & 1u) + countBits(mask >> 1);
}

// Row of component bit `bit` in z for a component mask (-1 if absent).
constexpr int componentRow(unsigned mask, unsigned bit) {
  return (mask & bit) == 0u ? -1 : countBits(mask & (bit - 1u));
}

// Planar pose, any subset of (x, y, yaw): z = the selected states, H a selection.
template <typename Layout, unsigned Components = kPoseXYYaw>
struct PlanarPoseObservation {
  static_assert(Components >= 1u && Components <= kPoseXYYaw, "a non-empty subset of x, y, yaw");
  static constexpr int N = Layout::kDim;
  static constexpr int M = countBits(Components);
  static constexpr int kYawRow = componentRow(Components, kPoseYaw);
  static constexpr unsigned kAngularRows = kYawRow >= 0 ? (1u << kYawRow) : 0u;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    H.setZero();
    int row = 0;
    for (int i = 0; i < 3; ++i) {
      if (Components & (1u << i)) {
        h(row) = x(i);
        H(row, i) = 1.0;
        ++row;
      }
    }
  }
};

// Beacon receiver giving the trilaterated pose: z = (x, y, theta). H_b = [I_3 | 0].
template <typename Layout>
using PoseObservation = PlanarPoseObservation<Layout, kPoseXYYaw>;

// Yaw only (a compass without lag, an IMU's orientation): z = theta.
template <typename Layout>
using YawObservation = PlanarPoseObservation<Layout, kPoseYaw>;

// Position without heading (a pose source giving x, y): z = (x, y).
template <typename Layout>
using PositionObservation = PlanarPoseObservation<Layout, kPoseX | kPoseY>;

// Components of a body-velocity reading: forward speed (m/s) and yaw rate (rad/s), in that
// order in z (a nav_msgs/Odometry twist: linear.x, angular.z).
enum VelocityComponents : unsigned {
  kBodySpeed = 1u,
  kBodyYawRate = 2u,
  kBodySpeedAndYawRate = 3u
};

// Body velocity as a measurement of the velocity states (VelocityLayout).
template <typename Layout, unsigned Components = kBodySpeedAndYawRate>
struct BodyVelocityObservation {
  static_assert(Layout::kVelocity >= 0 && Layout::kYawRate >= 0,
                "body velocity is measured in a layout with velocity states; otherwise feed it "
                "as the control input (addControl)");
  static_assert(Components >= 1u && Components <= kBodySpeedAndYawRate, "speed and/or yaw rate");
  static constexpr int N = Layout::kDim;
  static constexpr int M = countBits(Components);
  static constexpr unsigned kAngularRows = 0u;  // a rate is not wrapped
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    H.setZero();
    int row = 0;
    if (Components & kBodySpeed) {
      h(row) = x(Layout::kVelocity);
      H(row++, Layout::kVelocity) = 1.0;
    }
    if (Components & kBodyYawRate) {
      h(row) = x(Layout::kYawRate);
      H(row, Layout::kYawRate) = 1.0;
    }
  }
};

// Yaw rate (a gyro, an IMU's angular_velocity.z): z = omega.
template <typename Layout>
using YawRateObservation = BodyVelocityObservation<Layout, kBodyYawRate>;

// Position of a GNSS antenna in the local ENU frame (east, north; the map frame, REP-105)
// from a sensor_msgs/NavSatFix converted by LocalEnuFrame: z = p + R(theta) lever_arm, with
// the antenna's offset from base_link in the body frame (m).
template <typename Layout>
struct EnuPositionObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 2;
  static constexpr unsigned kAngularRows = 0u;
  Eigen::Vector2d lever_arm = Eigen::Vector2d::Zero();
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    H.setZero();
    const double c = std::cos(x(kTheta));
    const double s = std::sin(x(kTheta));
    const double ox = lever_arm.x();
    const double oy = lever_arm.y();
    h(0) = x(kX) + c * ox - s * oy;
    h(1) = x(kY) + s * ox + c * oy;
    H(0, kX) = 1.0;
    H(1, kY) = 1.0;
    H(0, kTheta) = -s * ox - c * oy;
    H(1, kTheta) = c * ox - s * oy;
  }
};

// Geometry of the ultrasonic beacon system (appendix C): two receivers on the robot (body
// frame, metres) and two emitters fixed in the map; height is the emitters' height above the
// receivers (the ranges are 3-D, the state is planar).
struct BeaconGeometry {
  std::array<Eigen::Vector2d, 2> receivers{Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d(0.0, -0.3)};
  std::array<Eigen::Vector2d, 2> emitters{Eigen::Vector2d(0.5, 9.5), Eigen::Vector2d(9.5, 9.5)};
  double height = 0.0;
};

// Range-only beacons: z = the four receiver-emitter ranges, row 2*i + j for receiver i and
// emitter j. Two receivers make the heading observable.
template <typename Layout>
struct BeaconRangeObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 4;
  static constexpr unsigned kAngularRows = 0u;
  BeaconGeometry geometry;

  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    H.setZero();
    const double c = std::cos(x(kTheta));
    const double s = std::sin(x(kTheta));
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d& o = geometry.receivers[i];
      const Eigen::Vector2d rotated(c * o.x() - s * o.y(), s * o.x() + c * o.y());
      const Eigen::Vector2d d_rotated(-s * o.x() - c * o.y(), c * o.x() - s * o.y());
      const Eigen::Vector2d receiver = Eigen::Vector2d(x(kX), x(kY)) + rotated;
      for (int j = 0; j < 2; ++j) {
        const Eigen::Vector2d delta = geometry.emitters[j] - receiver;
        const double r = std::sqrt(delta.squaredNorm() + geometry.height * geometry.height);
        const int row = 2 * i + j;
        h(row) = r;
        const double inv = r > 1e-9 ? 1.0 / r : 0.0;
        H(row, kX) = -delta.x() * inv;
        H(row, kY) = -delta.y() * inv;
        H(row, kTheta) = -delta.dot(d_rotated) * inv;
      }
    }
  }
};

// Bearings to M known landmarks, relative to the robot's heading (CCW, REP-103):
// z_j = atan2(l_y - y, l_x - x) - theta.
template <typename Layout, int Landmarks>
struct BearingObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = Landmarks;
  static_assert(M >= 1 && M <= kMaxMeasurementDim, "1..kMaxMeasurementDim landmarks");
  static constexpr unsigned kAngularRows = (1u << M) - 1u;
  std::array<Eigen::Vector2d, M> landmarks{};

  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    H.setZero();
    for (int j = 0; j < M; ++j) {
      const double dx = landmarks[j].x() - x(kX);
      const double dy = landmarks[j].y() - x(kY);
      const double q = std::fmax(dx * dx + dy * dy, 1e-12);
      h(j) = wrapAngle(std::atan2(dy, dx) - x(kTheta));
      H(j, kX) = dy / q;
      H(j, kY) = -dx / q;
      H(j, kTheta) = -1.0;
    }
  }
};

}  // namespace state
}  // namespace fusion_core
