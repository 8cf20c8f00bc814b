#pragma once
// The centralized EKF (thesis 3.15-3.23), the reference the distributed nodes are compared
// with: one filter, normally over the shared 6-state layout of appendix D (variant A), that
// sees every sensor's measurement. Measurements with the same stamp form a group that is
// linearised at the group's prior and applied jointly (the batch form of 3.21-3.23); for
// linear h this equals the sequential updates.

#include "fusion_core/state/chi_square.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/process_model.h"

#include <cmath>

namespace fusion_core {
namespace state {

template <typename Layout>
class CentralizedEkf {
 public:
  static constexpr int N = Layout::kDim;
  using Vector = StateVector<N>;
  using Matrix = StateMatrix<N>;

  CentralizedEkf(const ProcessModel<Layout>& process, const ChiSquareGate& gate)
      : process_(process), gate_(gate) {}

  void reset(double stamp, const Vector& x0, const Matrix& P0) {
    x_ = x0;
    P_ = P0;
    t_ = stamp;
    open_ = false;
  }

  bool addControl(double stamp, const Control& u) {
    if (controls_.full()) advanceTo(controls_.stamp(1));  // keep every control needed
    return controls_.add(stamp, u);
  }

  // Starts a group of measurements taken at `stamp` (predicts to it; the group's prior).
  void beginGroup(double stamp) {
    advanceTo(stamp);
    Y_sum_.setZero();
    g_.setZero();
    open_ = true;
  }

  // Validates (3.18-3.20) a measurement against the group's prior and, if it passes, adds it
  // to the group. Returns whether it was accepted; nis receives the test statistic.
  template <typename Observation>
  bool addMeasurement(const Observation& observation,
                      const Eigen::Matrix<double, Observation::M, Observation::M>& R,
                      const Eigen::Matrix<double, Observation::M, 1>& z, double* nis = nullptr) {
    constexpr int M = Observation::M;
    Measurement<M> h;
    Jacobian<M, N> H;
    observation.evaluate(x_, h, H);
    Measurement<M> nu = z - h;
    wrapRows(nu, Observation::kAngularRows);
    const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
    Eigen::LLT<Eigen::Matrix<double, M, M>> s_llt(S);
    if (s_llt.info() != Eigen::Success || !nu.allFinite()) {
      return false;
    }
    const double d2 = nu.dot(s_llt.solve(nu));
    if (nis != nullptr) *nis = d2;
    if (!gate_.accepts(d2, M)) {
      return false;
    }
    const Eigen::Matrix<double, M, M> R_inv =
        R.llt().solve(Eigen::Matrix<double, M, M>::Identity());
    Y_sum_ += H.transpose() * R_inv * H;
    g_ += H.transpose() * (R_inv * nu);
    return true;
  }

  // Applies the group: P+^-1 = P-^-1 + sum H^T R^-1 H (3.22), x+ = x- + P+ sum H^T R^-1 nu.
  void commitGroup() {
    if (!open_) return;
    open_ = false;
    if (Y_sum_.isZero(0.0)) return;
    const Matrix I = Matrix::Identity();
    Matrix info = P_.llt().solve(I) + Y_sum_;
    P_ = info.llt().solve(I);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    x_ += P_ * g_;
    wrapRows(x_, angularStates<Layout>());
  }

  void advanceTo(double t) {
    if (open_) commitGroup();
    if (t > t_) {
      predictAcrossControls(process_, controls_, t_, t, x_, P_);
      t_ = t;
      controls_.discardBefore(t_);
    }
  }

  // The estimate predicted to t, without changing the filter.
  void predicted(double t, Vector& x, Matrix& P) const {
    x = x_;
    P = P_;
    predictAcrossControls(process_, controls_, t_, t, x, P);
  }

  const Vector& mean() const { return x_; }
  const Matrix& covariance() const { return P_; }
  double lastUpdate() const { return t_; }

 private:
  ProcessModel<Layout> process_;
  ChiSquareGate gate_;
  ControlSchedule controls_;
  Vector x_ = Vector::Zero();
  Matrix P_ = Matrix::Identity();
  double t_ = 0.0;
  bool open_ = false;
  Matrix Y_sum_ = Matrix::Zero();
  Vector g_ = Vector::Zero();
};

}  // namespace state
}  // namespace fusion_core
