#pragma once
// A local filter node (thesis 3.3.2, 3.4): one logical sensor's EKF over its own state layout
// that exchanges information contributions over the first K states with its peers.
//
// Cycle, as in Fig. 3-2 and Ch. 5: observe() (predict, internal validation, local update,
// contribution), receive() during the listen window, assimilate() at its end. Everything in
// these calls works on fixed-size Eigen types and fixed-capacity buffers: no heap allocation.

#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/observation_models.h"
#include "fusion_core/state/process_model.h"

#include <algorithm>
#include <cmath>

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
  using typename Base::ContributionType;

  LocalFilterNode(int id, std::string name, const NodeOptions& options,
                  const ProcessModel<Layout>& process, const Observation& observation,
                  const MeasurementNoise& R, const Vector& x0, const Matrix& P0)
      : Base(id, std::move(name), options),
        process_(process),
        observation_(observation),
        R_(R),
        R_inv_(R.llt().solve(MeasurementNoise::Identity())),
        x0_(x0),
        P0_(P0),
        x_(x0),
        P_(P0) {}

  void reset(double stamp) override {
    x_ = x0_;
    P_ = P0_;
    t_ = stamp;
    queue_size_ = 0;
  }

  bool addControl(double stamp, const Control& u) override {
    // A node that has not updated for a long time (its sensor silent, no peers) would
    // overflow the schedule: predict past the oldest control first, so that none is lost.
    if (controls_.full()) {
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
    if (stamp < t_ - this->options_.epsilon) {
      ++this->stats_.obsolete;
      return ObservationOutcome::kObsolete;
    }
    predictTo(stamp);

    // Internal validation (3.27-3.29).
    Measurement<M> h;
    Jacobian<M, N> H;
    observation_.evaluate(x_, h, H);
    Measurement<M> nu = reading.z.template head<M>() - h;
    wrapRows(nu, Observation::kAngularRows);
    const MeasurementNoise S = H * P_ * H.transpose() + R_;
    Eigen::LLT<MeasurementNoise> s_llt(S);
    if (s_llt.info() != Eigen::Success) {
      ++this->stats_.invalid;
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
    const Vector prior_mean = x_;
    const Matrix prior_cov = P_;
    const Matrix I = Matrix::Identity();
    const Eigen::Matrix<double, N, M> Ht_R_inv = H.transpose() * R_inv_;
    Matrix info = P_.llt().solve(I);
    info += Ht_R_inv * H;
    P_ = info.llt().solve(I);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    x_ += P_ * (Ht_R_inv * nu);
    wrapRows(x_, angularStates<Layout>());
    ++this->stats_.validated;

    if (out != nullptr) {
      // Pseudo-measurement about the prior (exact for linear h): z - h(x-) + H x-.
      const Measurement<M> z_pseudo = nu + H * prior_mean;
      out->sender = this->id_;
      out->slot = reading.slot;
      out->stamp = stamp;
      bool filled = true;
      if constexpr (K == N) {
        fillContribution<K, M>(z_pseudo, R_, H, *out);
        out->reference = prior_mean;
      } else {
        if (H.template rightCols<N - K>().isZero(0.0)) {
          const Jacobian<M, K> Hc = H.template leftCols<K>();
          fillContribution<K, M>(z_pseudo, R_, Hc, *out);
          out->reference = prior_mean.template head<K>();
        } else {
          filled = fillMarginalContribution<K>(
              prior_mean.template head<K>(), prior_cov.template topLeftCorner<K, K>(),
              x_.template head<K>(), P_.template topLeftCorner<K, K>(), exchangedAngular(), *out);
        }
      }
      if (!filled) {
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
    if (c.sender < 0 || c.sender >= kMaxNodes || c.sender == this->id_) {
      return false;
    }
    PeerCounters& counters = this->counters_[c.sender];
    ++counters.received;
    counters.slots_seen = std::max(counters.slots_seen, c.slot + 1);
    if (queue_size_ == kQueueCapacity) {
      ++counters.overflow;
      return false;
    }
    queue_[queue_size_++] = c;
    return true;
  }

  void assimilate() override {
    std::array<std::size_t, kQueueCapacity> order;
    for (std::size_t i = 0; i < queue_size_; ++i) order[i] = i;
    // Time order; ties by sender and slot, so the result does not depend on arrival order.
    std::sort(order.begin(), order.begin() + queue_size_, [this](std::size_t a, std::size_t b) {
      const ContributionType& ca = queue_[a];
      const ContributionType& cb = queue_[b];
      if (ca.stamp != cb.stamp) return ca.stamp < cb.stamp;
      if (ca.sender != cb.sender) return ca.sender < cb.sender;
      return ca.slot < cb.slot;
    });
    const double eps = this->options_.epsilon;
    std::size_t i = 0;
    while (i < queue_size_) {
      const ContributionType& first = queue_[order[i]];
      if (first.stamp < t_ - eps || !std::isfinite(first.stamp)) {
        ++this->counters_[first.sender].obsolete;  // (3.61)
        ++i;
        continue;
      }
      // A group: every datum within epsilon of the first one, assimilated jointly.
      std::size_t end = i + 1;
      while (end < queue_size_ && queue_[order[end]].stamp <= first.stamp + eps) ++end;
      if (first.stamp > t_ + eps) {
        predictTo(first.stamp);  // (3.74-3.76)
      }
      assimilateGroup(order, i, end);
      i = end;
    }
    queue_size_ = 0;
  }

  void advanceTo(double t) override {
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
  double stateValue(int i) const override { return x_(i); }
  double stateCovariance(int i, int j) const override { return P_(i, j); }

  const Vector& mean() const { return x_; }
  const Matrix& covariance() const { return P_; }
  const Observation& observation() const { return observation_; }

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

  // Validates each datum of the group against the prediction before the group (so their
  // order does not matter) and adds the accepted ones in information form (3.38-3.39):
  //   P+^-1 = P-^-1 + sum Y_j,  x+ = x- + P+ sum H_j^T R_j^-1 (z_j - H_j x-).
  void assimilateGroup(const std::array<std::size_t, kQueueCapacity>& order, std::size_t begin,
                       std::size_t end) {
    const StateVector<K> xc = x_.template head<K>();
    const StateMatrix<K> Pc = P_.template topLeftCorner<K, K>();
    StateMatrix<K> Y_sum = StateMatrix<K>::Zero();
    StateVector<K> g = StateVector<K>::Zero();
    bool any = false;
    for (std::size_t k = begin; k < end; ++k) {
      const ContributionType& c = queue_[order[k]];
      PeerCounters& counters = this->counters_[c.sender];
      PseudoMeasurement<K> pm;
      if (!this->options_.assimilate_peers || !reconstructPseudoMeasurement(c, pm)) {
        ++counters.rejected;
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
      ++counters.validated;
      MeasurementVector nu = pm.z - c.H * alignToReference(c, xc, exchangedAngular());
      if (!c.reference.allFinite()) {
        const MeasurementMatrix S = pm.R + c.H * Pc * c.H.transpose();
        Eigen::LLT<MeasurementMatrix> s_llt(S);
        chooseHeadingBranch<K>(c.H, exchangedAngular(), s_llt, nu);
      }
      g += c.H.transpose() * (pm.W * nu);
      Y_sum += c.Y;
      any = true;
    }
    if (!any) return;
    const Matrix I = Matrix::Identity();
    Matrix info = P_.llt().solve(I);
    info.template topLeftCorner<K, K>() += Y_sum;
    P_ = info.llt().solve(I);
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    x_ += P_.template leftCols<K>() * g;
    wrapRows(x_, angularStates<Layout>());
  }

  ProcessModel<Layout> process_;
  Observation observation_;
  MeasurementNoise R_;
  MeasurementNoise R_inv_;
  Vector x0_;
  Matrix P0_;
  Vector x_;
  Matrix P_;
  double t_ = 0.0;
  ControlSchedule controls_;
  std::array<ContributionType, kQueueCapacity> queue_{};
  std::size_t queue_size_ = 0;
};

}  // namespace state
}  // namespace fusion_core
