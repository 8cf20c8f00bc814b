#pragma once
// Measurement models of the state logical sensors that fusion_core/state does not have yet, in
// its Observation concept (M, kAngularRows, evaluate), so that they plug into
// fusion_core::state::LocalFilterNode unchanged: a heading without the compass lag (an IMU's
// yaw) and a position without heading (a GNSS-like or pose source that gives x, y only).

#include <fusion_core/state/observation_models.h>

namespace fusion_nodes {

// z = theta. H = [0 0 1 0 ...].
template <typename Layout>
struct YawObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 1;
  static constexpr unsigned kAngularRows = 1u;
  void evaluate(const fusion_core::state::StateVector<N>& x, fusion_core::state::Measurement<M>& h,
                fusion_core::state::Jacobian<M, N>& H) const {
    h(0) = x(fusion_core::state::kTheta);
    H.setZero();
    H(0, fusion_core::state::kTheta) = 1.0;
  }
};

// z = (x, y). H = [I_2 0 ...].
template <typename Layout>
struct PositionObservation {
  static constexpr int N = Layout::kDim;
  static constexpr int M = 2;
  static constexpr unsigned kAngularRows = 0u;
  void evaluate(const fusion_core::state::StateVector<N>& x, fusion_core::state::Measurement<M>& h,
                fusion_core::state::Jacobian<M, N>& H) const {
    h = x.template head<2>();
    H.setZero();
    H.template leftCols<2>().setIdentity();
  }
};

}  // namespace fusion_nodes
