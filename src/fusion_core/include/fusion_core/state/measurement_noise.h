#pragma once
// The measurement noise R of one reading. Every standard ROS message carries a covariance;
// a sensor's configuration says whether to use it (`reading`) or a fixed R (`fixed`, the
// thesis's appendix D), may override the variance of chosen components and puts a floor
// under every variance (a driver reporting 0 or 1e-12 would otherwise make the filter
// overconfident). A covariance that is not finite, symmetric and positive definite after
// override and floor is rejected, never used.

#include "fusion_core/state/state_types.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <string>

namespace fusion_core {
namespace state {

enum class CovarianceSource { kFixed, kReading };

struct CovariancePolicy {
  CovarianceSource source = CovarianceSource::kFixed;
  // Empty, or one variance per component (unit^2); NaN keeps that component's variance.
  // An overridden component's correlations with the others are dropped.
  MeasurementVector override_variance;
  // Empty, or one minimum variance per component (unit^2).
  MeasurementVector floor_variance;
};

// Empty string if the policy fits a reading of dimension m, otherwise why not.
std::string checkCovariancePolicy(const CovariancePolicy& policy, int m);

enum class NoiseOutcome {
  kOk,        // R built from the configured source
  kFallback,  // source reading, but the reading has no covariance: the fixed R is used
  kInvalid,   // the resulting R is not a valid covariance: the reading must be rejected
};

// R of one reading: the reading's covariance (`reading_R`, m x m, or empty) or `fixed`, then
// the override, then the floor. out receives R; R_llt its Cholesky factor (kOk, kFallback).
template <int M>
NoiseOutcome effectiveNoise(const CovariancePolicy& policy,
                            const Eigen::Matrix<double, M, M>& fixed,
                            const MeasurementMatrix& reading_R, Eigen::Matrix<double, M, M>& out,
                            Eigen::LLT<Eigen::Matrix<double, M, M>>& R_llt) {
  NoiseOutcome outcome = NoiseOutcome::kOk;
  if (policy.source == CovarianceSource::kReading && reading_R.rows() == M &&
      reading_R.cols() == M) {
    out = reading_R.template topLeftCorner<M, M>();
  } else {
    if (policy.source == CovarianceSource::kReading) outcome = NoiseOutcome::kFallback;
    out = fixed;
  }
  if (!out.allFinite() || !out.isApprox(out.transpose(), 1e-9)) return NoiseOutcome::kInvalid;
  out = 0.5 * (out + out.transpose()).eval();
  if (policy.override_variance.size() == M) {
    for (int i = 0; i < M; ++i) {
      const double v = policy.override_variance(i);
      if (std::isnan(v)) continue;
      out.row(i).setZero();
      out.col(i).setZero();
      out(i, i) = v;
    }
  }
  if (policy.floor_variance.size() == M) {
    for (int i = 0; i < M; ++i) out(i, i) = std::fmax(out(i, i), policy.floor_variance(i));
  }
  R_llt.compute(out);
  if (R_llt.info() != Eigen::Success) return NoiseOutcome::kInvalid;
  return outcome;
}

}  // namespace state
}  // namespace fusion_core
