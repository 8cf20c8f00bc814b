#pragma once
// Fixed-size Eigen types of the state fusion (thesis chapter 3). Every dimension is known at
// compile time or bounded by kMaxMeasurementDim, so nothing in the update path allocates.

#include <Eigen/Core>

#include <cmath>

namespace fusion_core {
namespace state {

// Largest measurement a node handles (4 beacon ranges, up to 6 bearings).
constexpr int kMaxMeasurementDim = 6;
// Kept for source compatibility: senders are now named and a node takes any number of peers.
constexpr int kMaxNodes = 8;

template <int N>
using StateVector = Eigen::Matrix<double, N, 1>;
template <int N>
using StateMatrix = Eigen::Matrix<double, N, N>;

// Measurement-space quantities of run-time dimension m <= kMaxMeasurementDim.
using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasurementDim, 1>;
using MeasurementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                        kMaxMeasurementDim, kMaxMeasurementDim>;
template <int N>
using ObservationMatrix = Eigen::Matrix<double, Eigen::Dynamic, N, 0, kMaxMeasurementDim, N>;

// Heading to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// Wraps the rows of v whose bit is set in angular_rows.
template <typename Derived>
void wrapRows(Eigen::MatrixBase<Derived>& v, unsigned angular_rows) {
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    if (angular_rows & (1u << i)) {
      v(i) = wrapAngle(v(i));
    }
  }
}

}  // namespace state
}  // namespace fusion_core
