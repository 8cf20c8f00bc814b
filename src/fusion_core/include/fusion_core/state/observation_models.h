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

// Beacon receiver giving the trilaterated pose: z = (x, y, theta). H_b = [I_3 | 0].
template <typename Layout>
struct PoseObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 3;
  static constexpr unsigned kAngularRows = 1u << 2;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    h = x.template head<3>();
    H.setZero();
    H.template leftCols<3>().setIdentity();
  }
};

// A heading without the compass lag (an IMU's yaw): z = theta. H = [0 0 1 0 ...].
template <typename Layout>
struct YawObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 1;
  static constexpr unsigned kAngularRows = 1u;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    h(0) = x(kTheta);
    H.setZero();
    H(0, kTheta) = 1.0;
  }
};

// A position without heading (a GNSS-like or pose source giving x, y): z = (x, y). H = [I_2 0].
template <typename Layout>
struct PositionObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 2;
  static constexpr unsigned kAngularRows = 0u;
  void evaluate(const StateVector<N>& x, Measurement<M>& h, Jacobian<M, N>& H) const {
    h = x.template head<2>();
    H.setZero();
    H.template leftCols<2>().setIdentity();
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
