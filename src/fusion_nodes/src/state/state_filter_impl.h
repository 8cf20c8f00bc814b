#pragma once
// The StateFilter implementation over fusion_core's LocalFilterNode, instantiated per exchanged
// layout in state_filter_shared.cpp and state_filter_common.cpp (two translation units: the
// twelve filter types are heavy to compile).

#include <fusion_core/state/local_filter_node.h>
#include <fusion_core/state/state_fusion_config.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fusion_nodes/state/state_filter.h"

namespace fusion_nodes {
namespace state_filter_impl {
namespace fc = fusion_core::state;

// Local ids for peer names: 0 is this node, peers get 1..kMaxNodes-1 in order of appearance.
class PeerIds {
 public:
  // -1 when every id is taken.
  int idOf(const std::string& name) {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) return static_cast<int>(i) + 1;
    }
    if (static_cast<int>(names_.size()) + 1 >= fc::kMaxNodes) return -1;
    names_.push_back(name);
    accounts_.emplace_back();
    accounts_.back().sender = name;
    return static_cast<int>(names_.size());
  }
  PeerAccount& account(int id) { return accounts_[static_cast<std::size_t>(id - 1)]; }
  const std::vector<PeerAccount>& accounts() const { return accounts_; }

 private:
  std::vector<std::string> names_;
  std::vector<PeerAccount> accounts_;
};

template <typename Layout, typename Observation, int K>
class Filter final : public StateFilter {
 public:
  static constexpr int N = Layout::kDim;
  static constexpr std::size_t kK = K;
  using Node = fc::LocalFilterNode<Layout, Observation, K>;

  Filter(const FilterSpec& spec, const Observation& observation) : spec_(spec) {
    fc::SensorConfig noise;
    noise.process_noise = spec.process_noise;
    const fc::ProcessModel<Layout> process(spec.process, fc::processNoiseMatrix<Layout>(noise));
    Eigen::Matrix<double, Observation::M, Observation::M> R;
    R.setZero();
    for (int i = 0; i < Observation::M; ++i) R(i, i) = spec.measurement_variance[i];
    fc::StateVector<N> x0 = fc::StateVector<N>::Zero();
    fc::StateMatrix<N> P0 = fc::StateMatrix<N>::Identity() * spec.augmented_variance;
    x0.template head<3>() = spec.initial_pose;
    P0.template topLeftCorner<3, 3>() = spec.initial_covariance;
    if constexpr (Layout::kCompassLag >= 0) x0(Layout::kCompassLag) = spec.initial_pose(2);
    node_ = std::make_unique<Node>(0, spec.name, spec.options, process, observation, R, x0, P0);
  }

  const FilterSpec& spec() const override { return spec_; }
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

  ReceiveOutcome receive(const fusion_msgs::InformationContribution& msg) override {
    if (msg.sender == spec_.name) return ReceiveOutcome::kOwn;
    const int id = peers_.idOf(msg.sender);
    if (id < 0) return ReceiveOutcome::kTooManyPeers;
    PeerAccount& account = peers_.account(id);
    if (msg.layout != layoutName(spec_.layout) || msg.state_dim != K) {
      ++account.wrong_layout;
      return ReceiveOutcome::kWrongLayout;
    }
    fc::Contribution<K> c;
    if (!fromMessage(msg, &c)) {
      ++account.malformed;
      return ReceiveOutcome::kMalformed;
    }
    c.sender = id;
    return node_->receive(c) ? ReceiveOutcome::kQueued : ReceiveOutcome::kOverflow;
  }

  void assimilate() override { node_->assimilate(); }
  void advanceTo(double t) override { node_->advanceTo(t); }
  fc::CommonEstimate estimate() const override { return node_->estimate(); }
  fc::CommonEstimate predictedEstimate(double t) const override {
    return node_->predictedEstimate(t);
  }
  double lastUpdate() const override { return node_->lastUpdate(); }
  std::vector<std::string> stateNames() const override { return fc::stateNames<Layout>(); }
  Eigen::VectorXd state() const override { return node_->mean(); }
  Eigen::MatrixXd covariance() const override { return node_->covariance(); }
  const fc::NodeStats& stats() const override { return node_->stats(); }
  std::uint32_t slots() const override { return node_->slots(); }

  std::vector<PeerAccount> peers() const override {
    std::vector<PeerAccount> out = peers_.accounts();
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].counters = node_->counters(static_cast<int>(i) + 1);
    }
    return out;
  }

 private:
  void toMessage(const fc::Contribution<K>& c, fusion_msgs::InformationContribution* msg) const {
    const int m = static_cast<int>(c.H.rows());
    msg->header.stamp.fromSec(c.stamp);
    msg->sender = spec_.name;
    msg->slot = c.slot;
    msg->layout = layoutName(spec_.layout);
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

  static bool fromMessage(const fusion_msgs::InformationContribution& msg, fc::Contribution<K>* c) {
    const int m = msg.measurement_dim;
    if (m < 1 || m > fc::kMaxMeasurementDim || msg.information_vector.size() != kK ||
        msg.information_matrix.size() != kK * kK ||
        msg.observation_matrix.size() != static_cast<std::size_t>(m) * kK ||
        !(msg.reference.empty() || msg.reference.size() == kK)) {
      return false;
    }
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

  FilterSpec spec_;
  std::unique_ptr<Node> node_;
  PeerIds peers_;
};

template <typename Layout, typename Observation, int K>
std::unique_ptr<StateFilter> make(const FilterSpec& spec, const Observation& observation = {}) {
  return std::make_unique<Filter<Layout, Observation, K>>(spec, observation);
}

// One line per model: the layout of its node in each variant and its observation model.
template <int K, typename CompassL, typename CommonL, typename OdometerL>
std::unique_ptr<StateFilter> makeFor(const FilterSpec& spec) {
  switch (spec.model) {
    case MeasurementModel::kCompass:
      return make<CompassL, fc::CompassObservation<CompassL>, K>(spec);
    case MeasurementModel::kYaw:
      return make<CommonL, fc::YawObservation<CommonL>, K>(spec);
    case MeasurementModel::kPosition:
      return make<CommonL, fc::PositionObservation<CommonL>, K>(spec);
    case MeasurementModel::kPose:
      return make<CommonL, fc::PoseObservation<CommonL>, K>(spec);
    case MeasurementModel::kOdometer:
      return make<OdometerL, fc::OdometerObservation<OdometerL>, K>(spec);
    case MeasurementModel::kBeaconRanges: {
      fc::BeaconRangeObservation<CommonL> ranges;
      ranges.geometry = spec.beacon_geometry;
      return make<CommonL, fc::BeaconRangeObservation<CommonL>, K>(spec, ranges);
    }
  }
  throw std::invalid_argument("unknown measurement model");
}

}  // namespace state_filter_impl

// Defined in state_filter_shared.cpp and state_filter_common.cpp.
std::unique_ptr<StateFilter> makeThesisSharedFilter(const FilterSpec& spec);
std::unique_ptr<StateFilter> makeCommonFilter(const FilterSpec& spec);

}  // namespace fusion_nodes
