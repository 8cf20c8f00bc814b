#pragma once
// A local filter node (thesis 3.3.2, 3.4): one logical sensor's EKF over its own state layout
// that exchanges information contributions over the first K states with its peers.
//
// Cycle, as in Fig. 3-2 and Ch. 5: observe() (predict, internal validation, local update,
// contribution), receive() during the listen window, assimilate() at its end. Everything in
// these calls works on fixed-size Eigen types and fixed-capacity buffers: no heap allocation
// (a peer's first contribution adds it to the peer table, once).
//
// The own update is the thesis's information form (3.30-3.32); received data are added one
// after the other in Kalman form with the Cholesky factor of each m x m innovation
// covariance (no n x n inverse), which equals the joint information update. observe() and
// advanceTo() first assimilate the queued data stamped before their time, so no call order
// loses received data.

#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/measurement_noise.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/process_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fusion_core {
namespace state {

template <typename Layout, typename Observation, int K>
class LocalFilterNode final : public FusionNode<K> {
 public:
  static constexpr int N = Layout::kDim;
  static constexpr int M = Observation::M;
  static constexpr std::size_t kQueueCapacity = 32;
  static_assert(K <= N, "the exchanged states are the first K states of the layout");
  static_assert(Observation::N == N, "observation model of another layout");
  using Base = FusionNode<K>;
  using Vector = StateVector<N>;
  using Matrix = StateMatrix<N>;
  using MeasurementNoise = Eigen::Matrix<double, M, M>;
  using Base::receive;
  using typename Base::ContributionType;

  LocalFilterNode(int id, std::string name, const NodeOptions& options,
                  const ProcessModel<Layout>& process, const Observation& observation,
                  const MeasurementNoise& R, const Vector& x0, const Matrix& P0)
      : Base(id, std::move(name), options),
        process_(process),
        observation_(observation),
        R_(R),
        x0_(x0),
        P0_(P0),
        x_(x0),
        P_(P0) {}

  // The layout id of the exchanged states, which every contribution carries.
  static constexpr LayoutId exchangedLayoutId() { return exchangedLayout<Layout, K>(); }

  // How R is chosen per reading (fixed R by default, the thesis). False, with the reason in
  // *why, for a policy of another dimension or with invalid values.
  bool setCovariancePolicy(const CovariancePolicy& policy, std::string* why = nullptr) {
    const std::string error = checkCovariancePolicy(policy, M);
    if (!error.empty()) {
      if (why != nullptr) *why = error;
      return false;
    }
    policy_ = policy;
    return true;
  }
  const CovariancePolicy& covariancePolicy() const { return policy_; }

  void reset(double stamp) override {
    x_ = x0_;
    P_ = P0_;
    t_ = stamp;
    queue_size_ = 0;
  }

  // Sets the estimate (e.g. rviz's "2D Pose Estimate") at stamp and clears the queue.
  void resetTo(double stamp, const Vector& x, const Matrix& P) {
    reset(stamp);
    x_ = x;
    P_ = P;
  }

  bool addControl(double stamp, const Control& u) override {
    // A node that has not updated for a long time (its sensor silent, no peers) would
    // overflow the schedule: predict past the oldest control first, so that none is lost.
    if (controls_.full()) {
      assimilateUpTo(controls_.stamp(1));
      predictTo(controls_.stamp(1));
    }
    return controls_.add(stamp, u);
  }

  ObservationOutcome observe(const SensorReading& reading, ContributionType* out) override {
    this->noteSlot(reading.slot);
    ++this->stats_.readings;
    if (reading.z.size() != M || !reading.z.allFinite() || !std::isfinite(reading.stamp)) {
      ++this->stats_.invalid;
      return ObservationOutcome::kInvalid;
    }
    double stamp = reading.stamp;
    if (std::isfinite(reading.request_stamp) && reading.stamp < reading.request_stamp) {
      // Fig. 3-4: case I rejects a reading older than t_accept, case II takes it as made at
      // the request instant (or keeps its own stamp, if configured).
      if (reading.request_stamp - reading.stamp > this->options_.accept_delay) {
        ++this->stats_.late;
        return ObservationOutcome::kLate;
      }
      if (this->options_.late_reading_stamp == LateReadingStamp::kRequest) {
        stamp = reading.request_stamp;
      }
    }
    assimilateUpTo(stamp);  // queued peers' data older than the reading come first
    if (stamp < t_ - this->options_.epsilon) {
      ++this->stats_.obsolete;
      return ObservationOutcome::kObsolete;
    }
    MeasurementNoise R;
    Eigen::LLT<MeasurementNoise> R_llt;
    const NoiseOutcome noise = effectiveNoise<M>(policy_, R_, reading.R, R, R_llt);
    if (noise == NoiseOutcome::kInvalid) {
      ++this->stats_.invalid;
      ++this->stats_.bad_covariance;
      this->noteFailure(NumericalFailure::kMeasurementNoise, stamp);
      return ObservationOutcome::kInvalid;
    }
    if (noise == NoiseOutcome::kFallback) ++this->stats_.noise_fallback;
    predictTo(stamp);

    // Internal validation (3.27-3.29).
    Measurement<M> h;
    Jacobian<M, N> H;
    observation_.evaluate(x_, h, H);
    Measurement<M> nu = reading.z.template head<M>() - h;
    wrapRows(nu, Observation::kAngularRows);
    const Eigen::Matrix<double, N, M> PHt = P_ * H.transpose();
    const MeasurementNoise S = H * PHt + R;
    Eigen::LLT<MeasurementNoise> s_llt(S);
    if (s_llt.info() != Eigen::Success) {
      ++this->stats_.invalid;
      this->noteFailure(NumericalFailure::kInnovationCovariance, stamp);
      return ObservationOutcome::kInvalid;
    }
    const double nis = nu.dot(s_llt.solve(nu));
    this->stats_.last_nis = nis;
    this->stats_.last_nis_dof = M;
    if (!this->options_.internal_gate.accepts(nis, M)) {
      ++this->stats_.internal_rejected;
      return ObservationOutcome::kInternalRejected;
    }

    // Local update in the thesis's information form (3.30-3.32):
    //   P+^-1 = P-^-1 + H^T R^-1 H,  K = P+ H^T R^-1,  x+ = x- + K nu.
    // The Kalman form P- - P H^T S^-1 H P is cheaper, but with the thesis's P(0) = 1000 I
    // and unobserved augmented states it drifted enough to change the compass node's gate
    // decisions in the chapter-3 experiments; the information form reproduces them.
    const Vector prior_mean = x_;
    const Matrix prior_cov = P_;
    const Matrix I = Matrix::Identity();
    const Eigen::Matrix<double, N, M> Ht_R_inv = R_llt.solve(H).transpose();
    const Eigen::LLT<Matrix> prior_llt(P_);
    Matrix info = prior_llt.solve(I);
    info.noalias() += Ht_R_inv * H;
    const Eigen::LLT<Matrix> info_llt(info);
    if (prior_llt.info() != Eigen::Success || info_llt.info() != Eigen::Success) {
      ++this->stats_.invalid;
      this->noteFailure(NumericalFailure::kInnovationCovariance, stamp);
      return ObservationOutcome::kInvalid;
    }
    P_ = info_llt.solve(I);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    x_ += P_ * (Ht_R_inv * nu);
    if (!x_.allFinite() || !P_.allFinite()) {
      x_ = prior_mean;
      P_ = prior_cov;
      ++this->stats_.invalid;
      this->noteFailure(NumericalFailure::kNonFiniteState, stamp);
      return ObservationOutcome::kInvalid;
    }
    wrapRows(x_, angularStates<Layout>());
    ++this->stats_.validated;

    if (out != nullptr) {
      // Pseudo-measurement about the prior (exact for linear h): z - h(x-) + H x-.
      out->sender = this->id_;
      out->sender_name = this->name_;
      out->layout = exchangedLayoutId();
      out->slot = reading.slot;
      out->stamp = stamp;
      if (!fillOwnContribution(nu, H, R_llt, PHt, S, prior_mean, prior_cov, stamp, *out)) {
        out->H.resize(0, K);  // nothing to send
      }
    }
    return ObservationOutcome::kValidated;
  }

  void missedSlot(std::uint32_t slot) override {
    this->noteSlot(slot);
    ++this->stats_.missing;
  }

  bool receive(const ContributionType& c) override {
    if (this->isOwn(c)) return false;
    const int peer = this->peerIndex(c);
    if (peer < 0) {
      ++this->stats_.unknown_sender;
      return false;
    }
    PeerCounters& counters = this->peers_[peer].counters;
    ++counters.received;
    counters.slots_seen = std::max(counters.slots_seen, c.slot + 1);
    if (c.layout != exchangedLayoutId()) {
      ++counters.layout_mismatch;
      ++this->stats_.layout_mismatch;
      return false;
    }
    if (std::isfinite(this->now_) && c.stamp > this->now_ + this->options_.future_tolerance) {
      ++counters.future;
      ++this->stats_.future;
      return false;
    }
    if (queue_size_ == kQueueCapacity) {
      ++counters.overflow;
      return false;
    }
    queue_[queue_size_] = c;
    queue_peer_[queue_size_] = peer;
    ++queue_size_;
    return true;
  }

  void assimilate() override { assimilateUpTo(std::numeric_limits<double>::infinity()); }

  void advanceTo(double t) override {
    if (!std::isfinite(t)) return;
    assimilateUpTo(t);
    if (t > t_) predictTo(t);
  }

  CommonEstimate estimate() const override { return common(t_, x_, P_); }

  CommonEstimate predictedEstimate(double t) const override {
    if (!(t > t_)) return estimate();
    Vector x = x_;
    Matrix P = P_;
    predictAcrossControls(process_, controls_, t_, t, x, P);
    return common(t, x, P);
  }

  double lastUpdate() const override { return t_; }
  int stateDim() const override { return N; }
  std::vector<std::string> stateNames() const override {
    return fusion_core::state::stateNames<Layout>();
  }
  double stateValue(int i) const override { return x_(i); }
  double stateCovariance(int i, int j) const override { return P_(i, j); }

  const Vector& mean() const { return x_; }
  const Matrix& covariance() const { return P_; }
  const Observation& observation() const { return observation_; }
  std::size_t queued() const { return queue_size_; }

 private:
  static constexpr unsigned exchangedAngular() {
    return angularStates<Layout>() & ((1u << K) - 1u);
  }

  static CommonEstimate common(double t, const Vector& x, const Matrix& P) {
    CommonEstimate e;
    e.stamp = t;
    e.mean = x.template head<3>();
    e.covariance = P.template topLeftCorner<3, 3>();
    return e;
  }

  void predictTo(double t) {
    if (t > t_) {
      predictAcrossControls(process_, controls_, t_, t, x_, P_);
      t_ = t;
      controls_.discardBefore(t_);
    }
  }

  // The contribution of an own validated reading. K = N, or an H that sees only exchanged
  // states: X = H^T R^-1 z, Y = H^T R^-1 H. Otherwise (variant B, H on private states) the
  // information increment on the marginal of the exchanged block (3.36-3.37), which by
  // Woodbury is again a measurement of the exchanged states:
  //   H_c = B^T A^-1, R_c = S - B^T A^-1 B, z_c = H_c x-_c + nu,
  // with A = P-_cc and B = (P- H^T)_c; R_c >= R is positive definite. False: no information.
  bool fillOwnContribution(const Measurement<M>& nu, const Jacobian<M, N>& H,
                           const Eigen::LLT<MeasurementNoise>& R_llt,
                           const Eigen::Matrix<double, N, M>& PHt, const MeasurementNoise& S,
                           const Vector& prior_mean, const Matrix& prior_cov, double stamp,
                           ContributionType& out) {
    if constexpr (K == N) {
      fillContributionFactored<K, M>(nu + H * prior_mean, R_llt, H, out);
      out.reference = prior_mean;
      return true;
    } else {
      const StateVector<K> prior_c = prior_mean.template head<K>();
      out.reference = prior_c;
      if (H.template rightCols<N - K>().isZero(0.0)) {
        const Jacobian<M, K> Hc = H.template leftCols<K>();
        fillContributionFactored<K, M>(nu + Hc * prior_c, R_llt, Hc, out);
        return true;
      }
      const Eigen::LLT<StateMatrix<K>> A_llt(prior_cov.template topLeftCorner<K, K>());
      if (A_llt.info() != Eigen::Success) {
        this->noteFailure(NumericalFailure::kMarginalCovariance, stamp);
        return false;
      }
      if constexpr (M <= K) {
        const Eigen::Matrix<double, K, M> B = PHt.template topRows<K>();
        const Eigen::Matrix<double, K, M> A_inv_B = A_llt.solve(B);
        const Jacobian<M, K> Hc = A_inv_B.transpose();
        const Eigen::LLT<MeasurementNoise> Rc_llt(S - B.transpose() * A_inv_B);
        const double scale = Hc.cwiseAbs().maxCoeff();
        // Full row rank (the usual case): the direct form. A rank-deficient H_c falls back
        // to the eigen-factorised increment below.
        if (Rc_llt.info() == Eigen::Success && scale > 0.0 && std::isfinite(scale)) {
          const Eigen::LLT<MeasurementNoise> G(Hc * Hc.transpose() / (scale * scale));
          if (G.info() == Eigen::Success) {
            fillContributionFactored<K, M>(nu + Hc * prior_c, Rc_llt, Hc, out);
            return true;
          }
        }
      }
      return fillMarginalContribution<K>(prior_c, prior_cov.template topLeftCorner<K, K>(),
                                         x_.template head<K>(), P_.template topLeftCorner<K, K>(),
                                         exchangedAngular(), out);
    }
  }

  // Assimilates the queued data stamped up to `limit` (3.61-3.78) and keeps the later ones:
  // sorted by (stamp, sender name, slot) so the result does not depend on arrival order;
  // data older than last update - epsilon are obsolete; data within epsilon of a group's
  // first datum are validated against the same prediction and assimilated together; a group
  // later than last update + epsilon is predicted to first.
  void assimilateUpTo(double limit) {
    if (queue_size_ == 0) return;
    std::array<std::size_t, kQueueCapacity> order;
    std::size_t count = 0;
    for (std::size_t i = 0; i < queue_size_; ++i) {
      if (!(queue_[i].stamp > limit)) order[count++] = i;
    }
    if (count == 0) return;
    std::sort(order.begin(), order.begin() + count, [this](std::size_t a, std::size_t b) {
      const ContributionType& ca = queue_[a];
      const ContributionType& cb = queue_[b];
      if (ca.stamp != cb.stamp) return ca.stamp < cb.stamp;
      const PeerName& na = this->peers_[queue_peer_[a]].name;
      const PeerName& nb = this->peers_[queue_peer_[b]].name;
      if (na != nb) return na < nb;
      return ca.slot < cb.slot;
    });
    const double eps = this->options_.epsilon;
    std::size_t i = 0;
    while (i < count) {
      const ContributionType& first = queue_[order[i]];
      if (first.stamp < t_ - eps || !std::isfinite(first.stamp)) {
        ++this->peers_[queue_peer_[order[i]]].counters.obsolete;  // (3.61)
        ++i;
        continue;
      }
      // A group: every datum within epsilon of the first one, assimilated jointly.
      std::size_t end = i + 1;
      while (end < count && queue_[order[end]].stamp <= first.stamp + eps) ++end;
      if (first.stamp > t_ + eps) {
        predictTo(first.stamp);  // (3.74-3.76)
      }
      assimilateGroup(order, i, end);
      i = end;
    }
    // Keep the later data, in arrival order.
    std::size_t kept = 0;
    for (std::size_t k = 0; k < queue_size_; ++k) {
      if (queue_[k].stamp > limit) {
        if (kept != k) {
          queue_[kept] = queue_[k];
          queue_peer_[kept] = queue_peer_[k];
        }
        ++kept;
      }
    }
    queue_size_ = kept;
  }

  // Validates each datum of the group against the prediction before the group (so their
  // order does not matter) and adds the accepted ones (3.38-3.39). Each accepted datum is a
  // linear measurement z_j = H_j x + v_j, R_j = H_j Y_j^- H_j^T, so adding them one after the
  // other in Kalman form equals the joint information update
  //   P+^-1 = P-^-1 + sum Y_j,  x+ = x- + P+ sum H_j^T R_j^-1 (z_j - H_j x-)
  // without an n x n inverse.
  void assimilateGroup(const std::array<std::size_t, kQueueCapacity>& order, std::size_t begin,
                       std::size_t end) {
    using Gain = Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxMeasurementDim>;
    const StateVector<K> xc = x_.template head<K>();
    const StateMatrix<K> Pc = P_.template topLeftCorner<K, K>();
    const Vector prior_mean = x_;
    const Matrix prior_cov = P_;
    bool any = false;
    for (std::size_t k = begin; k < end; ++k) {
      const ContributionType& c = queue_[order[k]];
      PeerCounters& counters = this->peers_[queue_peer_[order[k]]].counters;
      PseudoMeasurement<K> pm;
      if (!this->options_.assimilate_peers) {
        ++counters.rejected;
        continue;
      }
      if (!reconstructPseudoMeasurement(c, pm)) {
        ++counters.rejected;
        ++counters.malformed;
        this->noteFailure(NumericalFailure::kInformationMatrix, c.stamp);
        continue;
      }
      const ExternalTestResult test =
          externalTest<K>(this->options_.external_validation, c, xc, Pc, exchangedAngular());
      bool accept;
      if (!test.computable) {
        ++counters.untestable;
        accept = this->options_.accept_untestable &&
                 this->options_.external_validation != ExternalValidationMethod::kNew;
      } else {
        accept = this->options_.external_validation == ExternalValidationMethod::kNone ||
                 this->options_.external_gate.accepts(test.statistic, test.dof);
      }
      if (!accept) {
        ++counters.rejected;
        continue;
      }
      // Innovation against the group's prior (heading branch chosen there), moved by what
      // the earlier data of the group already changed.
      MeasurementVector nu = pm.z - c.H * alignToReference(c, xc, exchangedAngular());
      if (!c.reference.allFinite()) {
        const MeasurementMatrix S0 = pm.R + c.H * Pc * c.H.transpose();
        Eigen::LLT<MeasurementMatrix> s0_llt(S0);
        chooseHeadingBranch<K>(c.H, exchangedAngular(), s0_llt, nu);
      }
      nu -= c.H * (x_.template head<K>() - xc);
      const Gain PHt = P_.template leftCols<K>() * c.H.transpose();
      const MeasurementMatrix S = c.H * PHt.template topRows<K>() + pm.R;
      Eigen::LLT<MeasurementMatrix> s_llt(S);
      if (s_llt.info() != Eigen::Success) {
        ++counters.rejected;
        this->noteFailure(NumericalFailure::kInnovationCovariance, c.stamp);
        continue;
      }
      ++counters.validated;
      x_.noalias() += PHt * s_llt.solve(nu);
      P_.noalias() -= PHt * s_llt.solve(PHt.transpose());
      any = true;
    }
    if (!any) return;
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    if (!x_.allFinite() || !P_.allFinite()) {
      x_ = prior_mean;
      P_ = prior_cov;
      this->noteFailure(NumericalFailure::kNonFiniteState, t_);
      return;
    }
    wrapRows(x_, angularStates<Layout>());
  }

  ProcessModel<Layout> process_;
  Observation observation_;
  MeasurementNoise R_;
  CovariancePolicy policy_;
  Vector x0_;
  Matrix P0_;
  Vector x_;
  Matrix P_;
  double t_ = 0.0;
  ControlSchedule controls_;
  std::array<ContributionType, kQueueCapacity> queue_{};
  std::array<int, kQueueCapacity> queue_peer_{};
  std::size_t queue_size_ = 0;
};

}  // namespace state
}  // namespace fusion_core
