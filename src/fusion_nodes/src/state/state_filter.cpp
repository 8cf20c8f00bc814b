#include "fusion_nodes/state/state_filter.h"

#include <Eigen/Cholesky>

#include <map>
#include <stdexcept>

namespace fusion_nodes {
namespace fc = fusion_core::state;

namespace {

template <int K>
class Filter final : public StateFilter {
 public:
  static constexpr std::size_t kK = K;

  explicit Filter(const fc::NodeSpec& spec) : spec_(spec), node_(fc::makeNode<K>(spec)) {}

  const fc::NodeSpec& spec() const override { return spec_; }
  int exchangedDim() const override { return K; }
  void reset(double stamp) override { node_->reset(stamp); }
  bool addControl(double stamp, const fc::Control& u) override {
    return node_->addControl(stamp, u);
  }

  fc::ObservationOutcome observe(const fc::SensorReading& reading,
                                 fusion_msgs::InformationContribution* out, bool* send) override {
    fc::Contribution<K> c;
    const auto outcome = node_->observe(reading, &c);
    *send = outcome == fc::ObservationOutcome::kValidated && c.H.rows() > 0;
    if (*send) toMessage(c, out);
    return outcome;
  }

  ReceiveOutcome receive(const fusion_msgs::InformationContribution& msg, double now) override {
    if (msg.sender == spec_.name) return ReceiveOutcome::kOwn;
    if (msg.sender.empty()) return ReceiveOutcome::kMalformed;  // no peer to count it for
    Refused& refused = refused_[msg.sender];
    if (msg.layout != fc::layoutName(spec_.layout) || msg.state_dim != K) {
      ++refused.wrong_layout;
      return ReceiveOutcome::kWrongLayout;
    }
    fc::Contribution<K> c;
    if (!fromMessage(msg, &c)) {
      ++refused.malformed;
      return ReceiveOutcome::kMalformed;
    }
    const std::uint32_t future = node_->stats().future;
    if (node_->receive(c, now)) return ReceiveOutcome::kQueued;
    return node_->stats().future > future ? ReceiveOutcome::kFuture : ReceiveOutcome::kOverflow;
  }

  void assimilate() override { node_->assimilate(); }
  void advanceTo(double t) override { node_->advanceTo(t); }
  fc::CommonEstimate estimate() const override { return node_->estimate(); }
  fc::CommonEstimate predictedEstimate(double t) const override {
    return node_->predictedEstimate(t);
  }
  double lastUpdate() const override { return node_->lastUpdate(); }
  std::vector<std::string> stateNames() const override { return node_->stateNames(); }
  Eigen::VectorXd state() const override {
    Eigen::VectorXd x(node_->stateDim());
    for (int i = 0; i < x.size(); ++i) x(i) = node_->stateValue(i);
    return x;
  }
  Eigen::MatrixXd covariance() const override {
    const int n = node_->stateDim();
    Eigen::MatrixXd P(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) P(i, j) = node_->stateCovariance(i, j);
    }
    return P;
  }
  const fc::NodeStats& stats() const override { return node_->stats(); }
  std::uint32_t slots() const override { return node_->slots(); }

  std::vector<PeerAccount> peers() const override {
    std::vector<PeerAccount> out;
    for (std::size_t i = 0; i < node_->peerCount(); ++i) {
      PeerAccount a;
      a.sender = node_->peerName(i);
      a.counters = node_->peerCounters(i);
      out.push_back(a);
    }
    // Senders the core never saw (every datum refused here) are listed too.
    for (const auto& r : refused_) {
      auto it = out.begin();
      while (it != out.end() && it->sender != r.first) ++it;
      if (it == out.end()) {
        out.emplace_back();
        it = out.end() - 1;
        it->sender = r.first;
      }
      it->wrong_layout = r.second.wrong_layout;
      it->malformed = r.second.malformed;
    }
    return out;
  }

 private:
  struct Refused {
    std::uint32_t wrong_layout = 0;
    std::uint32_t malformed = 0;
  };

  void toMessage(const fc::Contribution<K>& c, fusion_msgs::InformationContribution* msg) const {
    const int m = static_cast<int>(c.H.rows());
    msg->header.stamp.fromSec(c.stamp);
    msg->sender = spec_.name;
    msg->slot = c.slot;
    msg->layout = fc::layoutName(spec_.layout);
    msg->state_dim = K;
    msg->measurement_dim = static_cast<std::uint8_t>(m);
    msg->information_vector.assign(c.X.data(), c.X.data() + K);
    msg->information_matrix.resize(kK * kK);
    msg->observation_matrix.resize(static_cast<std::size_t>(m) * kK);
    msg->reference.assign(c.reference.data(), c.reference.data() + K);
    for (int r = 0; r < K; ++r) {
      for (int col = 0; col < K; ++col) msg->information_matrix[r * K + col] = c.Y(r, col);
    }
    for (int r = 0; r < m; ++r) {
      for (int col = 0; col < K; ++col) msg->observation_matrix[r * K + col] = c.H(r, col);
    }
  }

  bool fromMessage(const fusion_msgs::InformationContribution& msg, fc::Contribution<K>* c) const {
    const int m = msg.measurement_dim;
    if (msg.sender.size() > fc::PeerName::kCapacity || m < 1 || m > fc::kMaxMeasurementDim ||
        msg.information_vector.size() != kK || msg.information_matrix.size() != kK * kK ||
        msg.observation_matrix.size() != static_cast<std::size_t>(m) * kK ||
        !(msg.reference.empty() || msg.reference.size() == kK)) {
      return false;
    }
    c->sender = -1;
    c->sender_name = fc::PeerName(msg.sender);
    c->layout = spec_.layout;
    c->slot = msg.slot;
    c->stamp = msg.header.stamp.toSec();
    c->H.resize(m, K);
    for (int r = 0; r < K; ++r) {
      c->X(r) = msg.information_vector[r];
      for (int col = 0; col < K; ++col) c->Y(r, col) = msg.information_matrix[r * K + col];
      if (!msg.reference.empty()) c->reference(r) = msg.reference[r];  // NaN stays unknown
    }
    for (int r = 0; r < m; ++r) {
      for (int col = 0; col < K; ++col) c->H(r, col) = msg.observation_matrix[r * K + col];
    }
    return c->X.allFinite() && c->Y.allFinite() && c->H.allFinite();
  }

  fc::NodeSpec spec_;
  std::unique_ptr<fc::FusionNode<K>> node_;
  std::map<std::string, Refused> refused_;
};

}  // namespace

std::unique_ptr<StateFilter> makeStateFilter(const fc::NodeSpec& spec) {
  switch (fc::exchangedDim(spec.layout)) {
    case 6:
      return std::make_unique<Filter<6>>(spec);
    case 5:
      return std::make_unique<Filter<5>>(spec);
    case 3:
      return std::make_unique<Filter<3>>(spec);
    default:
      throw fc::ConfigError(spec.name + ": layout " + fc::layoutName(spec.layout) +
                            " is not an exchanged layout");
  }
}

bool covarianceHealthy(const Eigen::MatrixXd& P) {
  if (P.rows() != P.cols() || P.rows() == 0 || !P.allFinite()) return false;
  if (!P.isApprox(P.transpose(), 1e-9)) return false;
  return Eigen::LLT<Eigen::MatrixXd>(P).info() == Eigen::Success;
}

}  // namespace fusion_nodes
