#pragma once
// Validation of the contributions received from other nodes (thesis 3.3.2.2 and 3.3.3).
//
// New test (3.56-3.58), the thesis's contribution and the default: in the sender's
// observation space,
//   v = H_j (Y_j^- X_j - x_i),  S = H_j (Y_j^- + P_i) H_j^T,  accept iff v^T S^-1 v <= gamma,
// with Y_j^- the pseudo-inverse (3.50) and (x_i, P_i) the receiver's prediction at the
// contribution's stamp. For full-row-rank H_j this is exactly the NIS of z_j against node
// i's prior, S = R_j + H_j P_i H_j^T, with dof = dim z_j; S is always invertible.
//
// Rao's test (3.48-3.49, or the simplified covariance 3.51): in state space,
//   v = Y_j^- X_j - H_j^T H_j x_i,  S = H_j^T [(H_j Y_j H_j^T)^-1 + H_j P_i H_j^T] H_j,
// n x n of rank <= dim z_j, so singular (not computable) for any sensor that sees fewer
// quantities than there are states (the compass).

#include "fusion_core/state/information_contribution.h"

#include <Eigen/LU>

namespace fusion_core {
namespace state {

enum class ExternalValidationMethod { kNew, kRao, kRaoSimplified, kNone };

struct ExternalTestResult {
  bool computable = false;
  double statistic = 0.0;
  int dof = 0;
};

template <int K>
ExternalTestResult newExternalTest(const Contribution<K>& c, const StateVector<K>& x,
                                   const StateMatrix<K>& P, unsigned angular_states) {
  ExternalTestResult result;
  MeasurementMatrix A_inv;
  if (!innerInformationInverse(c, A_inv)) {
    return result;
  }
  const StateMatrix<K> Y_pinv = c.H.transpose() * A_inv * c.H;  // Y^- (3.50)
  const StateVector<K> xa = alignToReference(c, x, angular_states);
  MeasurementVector v = c.H * (Y_pinv * c.X - xa);                   // (3.57)
  const MeasurementMatrix S = c.H * (Y_pinv + P) * c.H.transpose();  // (3.58)
  Eigen::LLT<MeasurementMatrix> s_llt(S);
  if (s_llt.info() != Eigen::Success) {
    return result;
  }
  if (!c.reference.allFinite()) chooseHeadingBranch<K>(c.H, angular_states, s_llt, v);
  result.computable = true;
  result.statistic = v.dot(s_llt.solve(v));
  result.dof = static_cast<int>(c.H.rows());
  return result;
}

template <int K>
ExternalTestResult raoExternalTest(const Contribution<K>& c, const StateVector<K>& x,
                                   const StateMatrix<K>& P, unsigned angular_states,
                                   bool simplified) {
  ExternalTestResult result;
  MeasurementMatrix A_inv;
  if (!innerInformationInverse(c, A_inv)) {
    return result;
  }
  const StateMatrix<K> Y_pinv = c.H.transpose() * A_inv * c.H;  // (3.50)
  const StateMatrix<K> HtH = c.H.transpose() * c.H;
  // (3.48) with the heading branch chosen in measurement space.
  MeasurementVector w = A_inv * (c.H * c.X) - c.H * alignToReference(c, x, angular_states);
  const MeasurementMatrix S_m = A_inv + c.H * P * c.H.transpose();
  Eigen::LLT<MeasurementMatrix> sm_llt(S_m);
  if (sm_llt.info() == Eigen::Success && !c.reference.allFinite()) {
    chooseHeadingBranch<K>(c.H, angular_states, sm_llt, w);
  }
  const StateVector<K> v = c.H.transpose() * w;
  StateMatrix<K> S;
  if (simplified) {
    S = HtH * (Y_pinv + P) * HtH;  // (3.51), trailing factor read as H^T H
  } else {
    S = c.H.transpose() * S_m * c.H;  // (3.49)
  }
  Eigen::FullPivLU<StateMatrix<K>> lu(S);
  lu.setThreshold(1e-10);
  result.dof = K;
  if (!lu.isInvertible()) {
    return result;  // rank(S) <= dim z < K: the test cannot be evaluated
  }
  result.computable = true;
  result.statistic = v.dot(lu.solve(v));
  return result;
}

template <int K>
ExternalTestResult externalTest(ExternalValidationMethod method, const Contribution<K>& c,
                                const StateVector<K>& x, const StateMatrix<K>& P,
                                unsigned angular_states) {
  switch (method) {
    case ExternalValidationMethod::kRao:
      return raoExternalTest<K>(c, x, P, angular_states, false);
    case ExternalValidationMethod::kRaoSimplified:
      return raoExternalTest<K>(c, x, P, angular_states, true);
    case ExternalValidationMethod::kNone: {
      ExternalTestResult r;
      r.computable = true;
      r.dof = static_cast<int>(c.H.rows());
      return r;
    }
    case ExternalValidationMethod::kNew:
    default:
      return newExternalTest<K>(c, x, P, angular_states);
  }
}

}  // namespace state
}  // namespace fusion_core
