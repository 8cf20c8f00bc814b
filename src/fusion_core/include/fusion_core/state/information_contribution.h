#pragma once
// The information contribution a node broadcasts after its own measurement passed internal
// validation (thesis 3.40-3.41, 3.60): {t, X = H^T R^-1 z, Y = H^T R^-1 H, H}, over the K
// exchanged states (K = 6 in appendix D variant A, K = 3, the common (x, y, theta), in
// variant B). For a nonlinear h, z is the linearised pseudo-measurement
// z - h(x-) + H x- about the sender's prior x-, so that H x - z_pseudo ~ h(x) - z near x-.

#include "fusion_core/state/peer_name.h"
#include "fusion_core/state/state_layout.h"
#include "fusion_core/state/state_types.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fusion_core {
namespace state {

template <int K>
struct Contribution {
  int sender = -1;       // numeric id (the thesis's sensors); -1 when only the name is known
  PeerName sender_name;  // the sender's node name; empty: the peer is known by its id
  // Layout of the K exchanged states; a receiver of another layout rejects the datum.
  LayoutId layout = defaultExchangedLayout(K);
  std::uint32_t slot = 0;  // sender's measurement slot (counts its missing/rejected slots too)
  double stamp = 0.0;      // measurement time, not send time
  StateVector<K> X = StateVector<K>::Zero();
  StateMatrix<K> Y = StateMatrix<K>::Zero();
  ObservationMatrix<K> H;  // m x K
  // The sender's prior of the exchanged states, about which X was linearised. The receivers
  // use only its angular entries: they compare headings on its 2*pi branch, which (X, Y, H)
  // alone do not fix for a nonlinear or mixed row. NaN: unknown (the branch is then chosen
  // by chooseHeadingBranch). An extension of the thesis's message {t, X, Y, H}.
  StateVector<K> reference = StateVector<K>::Constant(std::numeric_limits<double>::quiet_NaN());
};

// Rewrites (Y, H) with H = the eigenvectors of Y with non-negligible eigenvalues (the
// digest's tip after 3.58): Y = H^T Lambda H, so that H Y H^T = Lambda is invertible and the
// receivers' pseudo-inverse (3.50) applies with dof = rank(Y). X is kept. Needed when H has
// more rows than independent directions (4 beacon ranges over 3 states) and for marginal
// increments. Returns false if Y carries no information.
template <int K>
bool factorizeInformation(Contribution<K>& c) {
  StateMatrix<K> Y = 0.5 * (c.Y + c.Y.transpose());
  Eigen::SelfAdjointEigenSolver<StateMatrix<K>> eig(Y);
  const StateVector<K>& lambda = eig.eigenvalues();
  const double largest = lambda.cwiseAbs().maxCoeff();
  if (!(largest > 0.0) || !std::isfinite(largest)) {
    return false;
  }
  int rank = 0;
  ObservationMatrix<K> H(std::min(K, kMaxMeasurementDim), K);
  StateMatrix<K> Y_clean = StateMatrix<K>::Zero();
  for (int i = K - 1; i >= 0 && rank < kMaxMeasurementDim; --i) {
    if (lambda(i) > 1e-9 * largest) {
      H.row(rank) = eig.eigenvectors().col(i).transpose();
      Y_clean += lambda(i) * eig.eigenvectors().col(i) * eig.eigenvectors().col(i).transpose();
      ++rank;
    }
  }
  H.conservativeResize(rank, K);
  c.H = H;
  c.Y = Y_clean;
  return true;
}

// X, Y and H from a measurement-space pseudo-measurement z (already linearised and with its
// angular rows on the branch of H x-) with noise covariance R.
template <int K, int M>
void fillContribution(const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R,
                      const Eigen::Matrix<double, M, K>& H, Contribution<K>& out) {
  const Eigen::Matrix<double, M, M> R_inv = R.llt().solve(Eigen::Matrix<double, M, M>::Identity());
  const Eigen::Matrix<double, K, M> Ht_R_inv = H.transpose() * R_inv;
  out.X = Ht_R_inv * z;
  out.Y = Ht_R_inv * H;
  out.H = H;
  // H must have full row rank for the receivers' (3.50); otherwise send the factorised form.
  Eigen::FullPivLU<Eigen::Matrix<double, M, K>> lu(H);
  lu.setThreshold(1e-9);
  if (lu.rank() < M) {
    factorizeInformation(out);
  }
}

// X, Y and H from a pseudo-measurement z with the Cholesky factor of its noise R: no
// inverse. With dependent rows (more rows than exchanged states, or four ranges that see
// only x, y, theta of six states) the factorised form is sent instead, so that the
// receivers' (3.50) applies. Rank by full-pivot LU of H (as fillContribution): a
// Cholesky-pivot test of H H^T passed the rank-3 four-range H as full rank.
template <int K, int M>
void fillContributionFactored(const Eigen::Matrix<double, M, 1>& z,
                              const Eigen::LLT<Eigen::Matrix<double, M, M>>& R_llt,
                              const Eigen::Matrix<double, M, K>& H, Contribution<K>& out) {
  const Eigen::Matrix<double, M, K> R_inv_H = R_llt.solve(H);
  out.X.noalias() = R_inv_H.transpose() * z;
  out.Y.noalias() = H.transpose() * R_inv_H;
  out.H = H;
  if constexpr (M > K) {
    factorizeInformation(out);
  } else {
    Eigen::FullPivLU<Eigen::Matrix<double, M, K>> lu(H);
    lu.setThreshold(1e-9);
    if (lu.rank() < M) {
      factorizeInformation(out);
    }
  }
}

// The receiver's estimate x moved to the 2*pi branch of the contribution's reference in its
// angular states (unchanged where the reference is unknown).
template <int K>
StateVector<K> alignToReference(const Contribution<K>& c, const StateVector<K>& x,
                                unsigned angular_states) {
  StateVector<K> aligned = x;
  for (int i = 0; i < K; ++i) {
    if ((angular_states & (1u << i)) && std::isfinite(c.reference(i))) {
      aligned(i) = c.reference(i) + wrapAngle(x(i) - c.reference(i));
    }
  }
  return aligned;
}

// Variant B with an observation of non-exchanged states (the compass's theta_c, the
// odometer's biases): the information increment of the measurement on the marginal of the
// exchanged block (the form of 3.36-3.37),
//   Y = (P+_cc)^-1 - (P-_cc)^-1,  X = (P+_cc)^-1 x+_c - (P-_cc)^-1 x-_c,
// with H = the eigenvectors of Y with non-negligible eigenvalues, so that the receivers'
// pseudo-inverse (3.50) and tests apply unchanged with dof = rank(Y). x+_c is taken on the
// 2*pi branch of x-_c. Returns false if there is no information to send.
template <int K>
bool fillMarginalContribution(const StateVector<K>& prior_mean, const StateMatrix<K>& prior_cov,
                              const StateVector<K>& posterior_mean,
                              const StateMatrix<K>& posterior_cov, unsigned angular_states,
                              Contribution<K>& out) {
  StateVector<K> delta = posterior_mean - prior_mean;
  wrapRows(delta, angular_states);
  const StateMatrix<K> I = StateMatrix<K>::Identity();
  const StateMatrix<K> prior_info = prior_cov.llt().solve(I);
  const StateMatrix<K> posterior_info = posterior_cov.llt().solve(I);
  out.Y = posterior_info - prior_info;
  if (!factorizeInformation(out)) {
    return false;
  }
  out.X = out.Y * prior_mean + posterior_info * delta;
  out.reference = prior_mean;
  return true;
}

// The measurement-space form a receiver reconstructs from {X, Y, H} with the pseudo-inverse
// of Y of (3.50), Y^- = H^T (H Y H^T)^-1 H:  z = H Y^- X, R = H Y^- H^T, W = R^-1.
template <int K>
struct PseudoMeasurement {
  MeasurementVector z;
  MeasurementMatrix R;
  MeasurementMatrix W;
};

// (H Y H^T)^-1, the inner inverse of the pseudo-inverse (3.50). False for an empty H or a
// non-positive-definite H Y H^T.
template <int K>
bool innerInformationInverse(const Contribution<K>& c, MeasurementMatrix& A_inv) {
  const Eigen::Index m = c.H.rows();
  if (m < 1 || m > kMaxMeasurementDim) {
    return false;
  }
  Eigen::LLT<MeasurementMatrix> llt(c.H * c.Y * c.H.transpose());
  if (llt.info() != Eigen::Success) {
    return false;
  }
  A_inv = llt.solve(MeasurementMatrix::Identity(m, m));
  return true;
}

// False when the contribution is malformed (non-finite, wrong shape, H Y H^T singular).
template <int K>
bool reconstructPseudoMeasurement(const Contribution<K>& c, PseudoMeasurement<K>& out) {
  const Eigen::Index m = c.H.rows();
  MeasurementMatrix A_inv;
  if (!c.X.allFinite() || !c.Y.allFinite() || !c.H.allFinite() || !std::isfinite(c.stamp) ||
      !innerInformationInverse(c, A_inv)) {
    return false;
  }
  const MeasurementMatrix HHt = c.H * c.H.transpose();
  out.R = HHt * A_inv * HHt;
  out.z = HHt * (A_inv * (c.H * c.X));
  Eigen::LLT<MeasurementMatrix> r_llt(out.R);
  if (r_llt.info() != Eigen::Success) {
    return false;
  }
  out.W = r_llt.solve(MeasurementMatrix::Identity(m, m));
  return true;
}

// Moves the innovation nu = z - H x to the 2*pi branch of the angular states that makes it
// smallest in the metric S^-1: nu -= 2 pi k H e, with e the angular-state indicator. For a
// row that observes a heading alone this is wrapping to (-pi, pi].
template <int K>
void chooseHeadingBranch(const ObservationMatrix<K>& H, unsigned angular_states,
                         const Eigen::LLT<MeasurementMatrix>& S, MeasurementVector& nu) {
  StateVector<K> e = StateVector<K>::Zero();
  for (int i = 0; i < K; ++i) {
    if (angular_states & (1u << i)) e(i) = 1.0;
  }
  const MeasurementVector b = H * e;
  if (b.squaredNorm() < 1e-24) {
    return;
  }
  const MeasurementVector Sb = S.solve(b);
  const double k = std::round(Sb.dot(nu) / (2.0 * M_PI * Sb.dot(b)));
  nu -= (2.0 * M_PI * k) * b;
}

}  // namespace state
}  // namespace fusion_core
