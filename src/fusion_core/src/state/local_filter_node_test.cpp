#include "fusion_core/state/local_filter_node.h"

#include "fusion_core/experiments/thesis_nodes.h"
#include "fusion_core/state/node_factory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace fusion_core {
namespace state {
namespace {

// Noise-free truth for the shared layout and noisy thesis measurements of it.
struct Truth {
  StateVector<6> x = StateVector<6>::Zero();
};

MeasurementVector measure(const StateFusionConfig& config, int sensor, const StateVector<6>& x,
                          std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, 1.0);
  MeasurementVector z;
  if (sensor == kCompassSensor) {
    z.resize(1);
    z(0) = wrapAngle(x(3) + scale * 0.02 * n(rng));
  } else if (sensor == kBeaconSensor && config.beacon_model == BeaconModel::kRanges) {
    BeaconRangeObservation<SharedLayout> ranges;
    ranges.geometry = config.beacon_geometry;
    Measurement<4> h;
    Jacobian<4, 6> H;
    ranges.evaluate(x, h, H);
    z = h;
    for (int i = 0; i < 4; ++i) z(i) += scale * 0.02 * n(rng);
  } else {
    z.resize(3);
    const bool odo = sensor == kOdometerSensor;
    z << x(0) + (odo ? x(4) : 0.0) + scale * 0.1 * n(rng),
        x(1) + (odo ? x(5) : 0.0) + scale * 0.1 * n(rng), wrapAngle(x(2) + scale * 0.1 * n(rng));
  }
  return z;
}

StateFusionConfig acceptEverything(StateFusionConfig config) {
  config.node.internal_gate = ChiSquareGate(1.0);
  config.node.external_gate = ChiSquareGate(1.0);
  config.node.external_validation = ExternalValidationMethod::kNone;
  config.node.epsilon = 1e-6;
  return config;
}

void runSynchronous(const StateFusionConfig& config, int steps, double max_error_allowed) {
  StateFusionConfig shared = config;
  shared.shared_model_uses_central_noise = true;  // the same Q everywhere
  NodeList<6> nodes = makeThesisNodes<6>(shared);
  ThesisCentralizedFilter central(shared);
  std::mt19937 rng(42);
  StateVector<6> truth = StateVector<6>::Zero();
  truth << 1.0, 2.0, 0.3, 0.3, 0.0, 0.0;
  for (auto& n : nodes) n->reset(0.0);
  central.reset(0.0);
  ProcessModel<SharedLayout> truth_model;
  const double dt = 0.1;
  double max_mean_error = 0.0, max_cov_error = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const Control u{0.8, k > steps / 2 ? 0.4 : 0.0};
    const double t0 = (k - 1) * dt;
    for (auto& n : nodes) n->addControl(t0, u);
    central.addControl(t0, u);
    StateMatrix<6> dummy = StateMatrix<6>::Zero();
    truth_model.propagate(truth, dummy, u, dt);
    const double t = k * dt;
    std::vector<Contribution<6>> sent;
    central.beginGroup(t);
    for (int s = 0; s < kThesisSensors; ++s) {
      SensorReading r;
      r.slot = k;
      r.stamp = t;
      r.z = measure(config, s, truth, rng);
      Contribution<6> c;
      ASSERT_EQ(nodes[s]->observe(r, &c), ObservationOutcome::kValidated);
      sent.push_back(c);
      ASSERT_TRUE(central.addMeasurement(s, r.z));
    }
    central.commitGroup();
    for (auto& n : nodes) {
      for (const auto& c : sent) n->receive(c);
      n->assimilate();
    }
    for (auto& n : nodes) {
      for (int i = 0; i < 6; ++i) {
        max_mean_error =
            std::max(max_mean_error, std::fabs(wrapAngle(n->stateValue(i) - central.mean()(i))));
        for (int j = 0; j < 6; ++j) {
          max_cov_error = std::max(
              max_cov_error, std::fabs(n->stateCovariance(i, j) - central.covariance()(i, j)));
        }
      }
    }
  }
  EXPECT_LT(max_mean_error, max_error_allowed);
  EXPECT_LT(max_cov_error, max_error_allowed);
}

TEST(DistributedFilter, EqualsTheCentralizedEkfWhenAllShareModelQAndData) {
  runSynchronous(acceptEverything(StateFusionConfig::thesisDefaults()), 200, 1e-9);
}

TEST(DistributedFilter, EqualsTheCentralizedEkfWithNonlinearBeaconRanges) {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  config.beacon_model = BeaconModel::kRanges;
  runSynchronous(acceptEverything(config), 200, 1e-9);
}

TEST(DistributedFilter, DiffersFromCentralizedWithPerNodeQ) {
  // The check above can fail: with appendix D's per-node Q the nodes are not the centralized
  // filter (digest 5.3 remark 2).
  StateFusionConfig config = acceptEverything(StateFusionConfig::thesisDefaults());
  config.shared_model_uses_central_noise = false;
  NodeList<6> nodes = makeThesisNodes<6>(config);
  ThesisCentralizedFilter central(config);
  for (auto& n : nodes) n->reset(0.0);
  nodes[0]->advanceTo(1.0);
  central.advanceTo(1.0);
  EXPECT_GT(std::fabs(nodes[0]->stateCovariance(0, 0) - central.covariance()(0, 0)), 1.0);
}

// A beacon-pose node of the per-sensor variant with a handful of peer contributions.
struct SmallNetwork {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  std::unique_ptr<FusionNode<3>> receiver;
  std::vector<Contribution<3>> contributions;

  explicit SmallNetwork(double spread) {
    config.node.epsilon = 0.01;
    receiver = makePerSensorNode(config, kBeaconSensor);
    receiver->reset(0.0);
    receiver->addControl(0.0, {1.0, 0.2});
    SensorReading own;
    own.slot = 0;
    own.stamp = 1.0;
    own.z = Eigen::Vector3d(1.0, 0.1, 0.2);
    receiver->observe(own, nullptr);
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 0.05);
    for (int k = 0; k < 6; ++k) {
      auto sender = makePerSensorNode(config, k % 2 == 0 ? kCompassSensor : kOdometerSensor);
      sender->reset(0.0);
      sender->addControl(0.0, {1.0, 0.2});
      SensorReading r;
      r.slot = k;
      r.stamp = 1.0 + spread * k;
      if (k % 2 == 0) {
        r.z = MeasurementVector::Constant(1, 0.2 + n(rng));
      } else {
        r.z = Eigen::Vector3d(1.0 + n(rng), 0.1 + n(rng), 0.2 + n(rng));
      }
      Contribution<3> c;
      EXPECT_EQ(sender->observe(r, &c), ObservationOutcome::kValidated);
      c.sender = 2 + k % 2 * 3;  // distinct peer ids
      c.slot = k;
      contributions.push_back(c);
    }
  }
};

TEST(LocalFilterNode, ArrivalOrderWithinACycleDoesNotChangeTheResult) {
  for (double spread : {0.0, 0.004, 0.03}) {  // one group, groups within eps, predictions
    SmallNetwork a(spread), b(spread);
    std::vector<Contribution<3>> shuffled = b.contributions;
    std::mt19937 rng(9);
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (const auto& c : a.contributions) a.receiver->receive(c);
    for (const auto& c : shuffled) b.receiver->receive(c);
    a.receiver->assimilate();
    b.receiver->assimilate();
    EXPECT_EQ(a.receiver->estimate().mean, b.receiver->estimate().mean) << spread;
    EXPECT_EQ(a.receiver->estimate().covariance, b.receiver->estimate().covariance);
    EXPECT_DOUBLE_EQ(a.receiver->lastUpdate(), b.receiver->lastUpdate());
    if (spread > 0.02) {
      EXPECT_DOUBLE_EQ(a.receiver->lastUpdate(), 1.0 + 5 * spread);
    }
  }
}

TEST(LocalFilterNode, JointAndSequentialFusionAtOneInstantAgree) {
  // Own update then the peer's (X, Y), against the joint form (3.72-3.73) from the prior.
  StateFusionConfig config = acceptEverything(StateFusionConfig::thesisDefaults());
  auto node = makeSharedModelNode(config, kBeaconSensor);
  auto peer = makeSharedModelNode(config, kOdometerSensor);
  node->reset(0.0);
  peer->reset(0.0);
  node->addControl(0.0, {0.5, 0.1});
  peer->addControl(0.0, {0.5, 0.1});
  const CommonEstimate unused = node->predictedEstimate(0.5);
  (void)unused;
  auto* beacon =
      dynamic_cast<LocalFilterNode<SharedLayout, PoseObservation<SharedLayout>, 6>*>(node.get());
  ASSERT_NE(beacon, nullptr);
  node->advanceTo(0.5);
  const StateVector<6> x_prior = beacon->mean();
  const StateMatrix<6> P_prior = beacon->covariance();
  SensorReading own;
  own.stamp = 0.5;
  own.z = Eigen::Vector3d(0.3, 0.05, 0.04);
  Contribution<6> own_c, peer_c;
  ASSERT_EQ(node->observe(own, &own_c), ObservationOutcome::kValidated);
  SensorReading other = own;
  other.z = Eigen::Vector3d(0.2, 0.1, 0.06);
  ASSERT_EQ(peer->observe(other, &peer_c), ObservationOutcome::kValidated);
  node->receive(peer_c);
  node->assimilate();
  const StateMatrix<6> info = P_prior.inverse() + own_c.Y + peer_c.Y;
  const StateMatrix<6> P_joint = info.inverse();
  const StateVector<6> x_joint = P_joint * (P_prior.inverse() * x_prior + own_c.X + peer_c.X);
  EXPECT_TRUE(beacon->covariance().isApprox(P_joint, 1e-9));
  EXPECT_LT((beacon->mean() - x_joint).norm(), 1e-9);

  // Two contributions in one group, or one per assimilate() call: the same.
  auto c1 = makeSharedModelNode(config, kCompassSensor);
  auto c2 = makeSharedModelNode(config, kCompassSensor);
  for (auto* n : {c1.get(), c2.get()}) {
    n->reset(0.0);
    n->advanceTo(0.5);
  }
  Contribution<6> second = own_c;
  second.sender = 4;
  c1->receive(own_c);
  c1->receive(peer_c);
  c1->receive(second);
  c1->assimilate();
  for (const auto* c : {&own_c, &peer_c, &second}) {
    c2->receive(*c);
    c2->assimilate();
  }
  EXPECT_TRUE(c1->estimate().covariance.isApprox(c2->estimate().covariance, 1e-9));
  EXPECT_LT((c1->estimate().mean - c2->estimate().mean).norm(), 1e-9);
}

TEST(LocalFilterNode, ARejectedMeasurementIsNotUsedNorTransmitted) {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makePerSensorNode(config, kBeaconSensor);
  node->reset(0.0);
  SensorReading r;
  r.stamp = 0.1;
  r.z = Eigen::Vector3d(1.0, 1.0, 0.0);
  Contribution<3> c;
  ASSERT_EQ(node->observe(r, &c), ObservationOutcome::kValidated);
  const CommonEstimate before = node->predictedEstimate(0.2);
  r.stamp = 0.2;
  r.z = Eigen::Vector3d(30.0, 1.0, 0.0);  // far outside the gate
  c.sender = -7;
  EXPECT_EQ(node->observe(r, &c), ObservationOutcome::kInternalRejected);
  EXPECT_EQ(c.sender, -7);                        // nothing written
  EXPECT_EQ(node->estimate().mean, before.mean);  // the prediction is the estimate
  EXPECT_EQ(node->stats().internal_rejected, 1u);
  r.z = Eigen::Vector2d(1.0, 2.0);
  EXPECT_EQ(node->observe(r, &c), ObservationOutcome::kInvalid);
}

TEST(LocalFilterNode, AsynchronousRulesObsoleteWithinEpsilonAndLater) {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  config.node.epsilon = 0.01;
  auto sender = makePerSensorNode(config, kOdometerSensor);
  auto node = makePerSensorNode(config, kBeaconSensor);
  sender->reset(0.0);
  node->reset(0.0);
  SensorReading r;
  r.stamp = 1.0;
  r.z = Eigen::Vector3d(0.0, 0.0, 0.0);
  node->observe(r, nullptr);
  auto contribution = [&](double stamp, std::uint32_t slot) {
    auto s = makePerSensorNode(config, kOdometerSensor);
    s->reset(0.0);
    SensorReading q;
    q.slot = slot;
    q.stamp = stamp;
    q.z = Eigen::Vector3d(0.01, 0.0, 0.0);
    Contribution<3> c;
    EXPECT_EQ(s->observe(q, &c), ObservationOutcome::kValidated);
    return c;
  };
  node->receive(contribution(0.98, 0));   // obsolete: older than 1.0 - eps
  node->receive(contribution(0.995, 1));  // within eps: assimilated at 1.0
  node->assimilate();
  EXPECT_EQ(node->counters(kOdometerSensor).obsolete, 1u);
  EXPECT_EQ(node->counters(kOdometerSensor).validated, 1u);
  EXPECT_DOUBLE_EQ(node->lastUpdate(), 1.0);
  node->receive(contribution(1.2, 2));  // later: predict to 1.2, then assimilate
  node->receive(contribution(1.1, 3));
  node->assimilate();
  EXPECT_DOUBLE_EQ(node->lastUpdate(), 1.2);
  EXPECT_EQ(node->counters(kOdometerSensor).validated, 3u);
  EXPECT_EQ(node->counters(kOdometerSensor).slots_seen, 4u);
  EXPECT_EQ(node->counters(kOdometerSensor).received, 4u);
  EXPECT_EQ(node->counters(kOdometerSensor).notReceived(10), 6u);
  // An own reading older than the last update is obsolete too.
  r.stamp = 1.15;
  EXPECT_EQ(node->observe(r, nullptr), ObservationOutcome::kObsolete);
}

TEST(LocalFilterNode, ALongSilenceLosesNoControlInput) {
  // 500 control changes (more than the schedule holds) with no reading: the prediction
  // still follows all of them.
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makePerSensorNode(config, kBeaconSensor);
  node->reset(0.0);
  PlanarPose truth;
  for (int i = 0; i < 500; ++i) {
    const Control u{1.0, i % 2 == 0 ? 0.5 : -0.3};
    node->addControl(0.05 * i, u);
    truth = stepUnicycle(truth, u, 0.05);
  }
  const CommonEstimate e = node->predictedEstimate(25.0);
  EXPECT_NEAR(e.mean(0), truth.x, 1e-9);
  EXPECT_NEAR(e.mean(1), truth.y, 1e-9);
  EXPECT_NEAR(e.mean(2), truth.theta, 1e-9);
}

TEST(LocalFilterNode, AcceptanceDelayForLatePhysicalReadings) {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  config.node.accept_delay = 0.02;
  auto node = makePerSensorNode(config, kBeaconSensor);
  node->reset(0.0);
  SensorReading r;
  r.z = Eigen::Vector3d(0.0, 0.0, 0.0);
  r.request_stamp = 1.0;
  r.stamp = 0.97;  // case I: too old
  EXPECT_EQ(node->observe(r, nullptr), ObservationOutcome::kLate);
  r.stamp = 0.99;  // case II: taken at the request instant
  Contribution<3> c;
  EXPECT_EQ(node->observe(r, &c), ObservationOutcome::kValidated);
  EXPECT_DOUBLE_EQ(c.stamp, 1.0);
  EXPECT_DOUBLE_EQ(node->lastUpdate(), 1.0);
  r.request_stamp = 1.1;
  r.stamp = 1.12;  // case III: after the request, its own stamp
  EXPECT_EQ(node->observe(r, &c), ObservationOutcome::kValidated);
  EXPECT_DOUBLE_EQ(c.stamp, 1.12);
  EXPECT_EQ(node->stats().late, 1u);
}

template <typename Observation>
void expectStandaloneLocalisation(const Observation& obs, double sigma, double tolerance) {
  const ProcessModel<CommonLayout> process(
      ProcessModelParameters{}, (StateMatrix<3>() << 0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.2).finished());
  constexpr int M = Observation::M;
  const Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Identity() * sigma * sigma;
  LocalFilterNode<CommonLayout, Observation, 3> node(0, "nonlinear", NodeOptions{}, process, obs, R,
                                                     StateVector<3>(4.5, 4.5, 0.3),
                                                     StateMatrix<3>::Identity() * 0.5);
  node.reset(0.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, sigma);
  StateVector<3> truth(5.0, 4.0, 0.0);
  StateMatrix<3> dummy;
  std::uint32_t validated = 0;
  for (int k = 1; k <= 300; ++k) {
    const Control u{0.5, 0.2};
    node.addControl((k - 1) * 0.1, u);
    process.propagate(truth, dummy, u, 0.1);
    Measurement<M> h;
    Jacobian<M, 3> H;
    obs.evaluate(truth, h, H);
    SensorReading r;
    r.slot = k;
    r.stamp = k * 0.1;
    r.z = h;
    for (int i = 0; i < M; ++i) r.z(i) += n(rng);
    if (node.observe(r, nullptr) == ObservationOutcome::kValidated) ++validated;
  }
  EXPECT_GT(validated, 280u);
  const CommonEstimate e = node.estimate();
  EXPECT_LT((e.mean.head<2>() - truth.head<2>()).norm(), tolerance);
  EXPECT_LT(std::fabs(wrapAngle(e.mean(2) - truth(2))), 0.1);
  EXPECT_LT(e.covariance(0, 0), 0.05);
}

TEST(LocalFilterNode, NonlinearBeaconRangesAndBearingsLocalise) {
  BeaconRangeObservation<CommonLayout> ranges;
  ranges.geometry.height = 1.0;
  expectStandaloneLocalisation(ranges, 0.02, 0.2);
  BearingObservation<CommonLayout, 3> bearings;
  bearings.landmarks = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 0.0),
                        Eigen::Vector2d(5.0, 10.0)};
  expectStandaloneLocalisation(bearings, 0.01, 0.2);
}

// A validated contribution of a fresh per-sensor node of `sensor` at `stamp`.
Contribution<3> freshContribution(const StateFusionConfig& config, int sensor, double stamp,
                                  std::uint32_t slot, const Eigen::Vector3d& z) {
  auto s = makePerSensorNode(config, sensor);
  s->reset(0.0);
  SensorReading q;
  q.slot = slot;
  q.stamp = stamp;
  q.z = sensor == kCompassSensor ? MeasurementVector(z.tail<1>()) : MeasurementVector(z);
  Contribution<3> c;
  EXPECT_EQ(s->observe(q, &c), ObservationOutcome::kValidated);
  return c;
}

TEST(LocalFilterNode, ObserveAndAssimilateLoseNothingByCallOrder) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  const Contribution<3> early =
      freshContribution(config, kOdometerSensor, 1.0, 0, Eigen::Vector3d(0.3, 0.1, 0.05));
  SensorReading r;
  r.stamp = 1.05;
  r.z = Eigen::Vector3d(0.2, 0.0, 0.0);
  // Order A: the peer's datum is queued, then the own (later) reading, then assimilate().
  auto a = makePerSensorNode(config, kBeaconSensor);
  a->reset(0.0);
  a->addControl(0.0, {0.5, 0.0});
  a->receive(early);
  ASSERT_EQ(a->observe(r, nullptr), ObservationOutcome::kValidated);
  a->assimilate();
  // Order B: assimilate() first, then the reading.
  auto b = makePerSensorNode(config, kBeaconSensor);
  b->reset(0.0);
  b->addControl(0.0, {0.5, 0.0});
  b->receive(early);
  b->assimilate();
  ASSERT_EQ(b->observe(r, nullptr), ObservationOutcome::kValidated);
  for (auto* n : {a.get(), b.get()}) {
    EXPECT_EQ(n->counters(kOdometerSensor).validated, 1u);
    EXPECT_EQ(n->counters(kOdometerSensor).obsolete, 0u);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a->stateValue(i), b->stateValue(i), 1e-12);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a->stateCovariance(i, j), b->stateCovariance(i, j), 1e-12);
  }
  // A datum later than the reading stays queued for the next assimilate().
  auto c = makePerSensorNode(config, kBeaconSensor);
  c->reset(0.0);
  c->receive(freshContribution(config, kOdometerSensor, 1.2, 1, Eigen::Vector3d(0.3, 0.1, 0.0)));
  ASSERT_EQ(c->observe(r, nullptr), ObservationOutcome::kValidated);
  EXPECT_EQ(c->counters(kOdometerSensor).validated, 0u);
  c->advanceTo(1.1);  // a silent slot's prediction does not drop it either
  c->assimilate();
  EXPECT_EQ(c->counters(kOdometerSensor).validated, 1u);
  EXPECT_DOUBLE_EQ(c->lastUpdate(), 1.2);
}

TEST(LocalFilterNode, NamedPeersAnyNumberOfThem) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makeUnicycleNode(config, "/robot/fusion/receiver",
                               {MeasurementKind::kPlanarPose, kPoseXYYaw});
  node->reset(0.0);
  const int peers = 12;  // more than the former fixed table of 8
  for (int k = 0; k < peers; ++k) {
    auto sender = makeUnicycleNode(config, "/robot/fusion/peer_" + std::to_string(k),
                                   {MeasurementKind::kYaw, 0u});
    sender->reset(0.0);
    SensorReading r;
    r.stamp = 0.5;
    r.z = MeasurementVector::Constant(1, 0.01 * k);
    Contribution<3> c;
    ASSERT_EQ(sender->observe(r, &c), ObservationOutcome::kValidated);
    EXPECT_EQ(c.sender_name.view(), "/robot/fusion/peer_" + std::to_string(k));
    EXPECT_TRUE(node->receive(c));
  }
  node->assimilate();
  EXPECT_EQ(node->peerCount(), static_cast<std::size_t>(peers));
  for (int k = 0; k < peers; ++k) {
    EXPECT_EQ(node->counters("/robot/fusion/peer_" + std::to_string(k)).validated, 1u);
  }
  // Its own name is not a peer.
  auto twin = makeUnicycleNode(config, "/robot/fusion/receiver", {MeasurementKind::kYaw, 0u});
  twin->reset(0.0);
  SensorReading r;
  r.stamp = 0.6;
  r.z = MeasurementVector::Constant(1, 0.0);
  Contribution<3> own;
  ASSERT_EQ(twin->observe(r, &own), ObservationOutcome::kValidated);
  EXPECT_FALSE(node->receive(own));
  EXPECT_EQ(node->peerCount(), static_cast<std::size_t>(peers));
}

TEST(LocalFilterNode, OtherLayoutsAndFutureStampsAreRejectedAndCounted) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makeVelocityNode(config, "velocity", {MeasurementKind::kYawRate, 0u});
  node->reset(0.0);
  // A 5-state odometer node (the thesis's augmented layout, exchanged whole) has the same K
  // but another layout.
  LocalFilterNode<OdometerLayout, OdometerObservation<OdometerLayout>, 5> odometer(
      7, "odometer", config.node, ProcessModel<OdometerLayout>(), {},
      Eigen::Matrix3d::Identity() * 0.2, StateVector<5>::Zero(), StateMatrix<5>::Identity());
  odometer.reset(0.0);
  SensorReading r;
  r.stamp = 0.1;
  r.z = Eigen::Vector3d(0.1, 0.0, 0.0);
  Contribution<5> c;
  ASSERT_EQ(odometer.observe(r, &c), ObservationOutcome::kValidated);
  EXPECT_EQ(c.layout, LayoutId::kOdometer);
  EXPECT_FALSE(node->receive(c));
  EXPECT_EQ(node->counters("odometer").layout_mismatch, 1u);
  EXPECT_EQ(node->stats().layout_mismatch, 1u);
  // The same data said to be of the velocity layout are taken; from the future they are not.
  c.layout = LayoutId::kVelocity;
  node->setClock(10.0);
  c.stamp = 10.0 + config.node.future_tolerance + 0.01;
  EXPECT_FALSE(node->receive(c));
  EXPECT_EQ(node->counters("odometer").future, 1u);
  c.stamp = 10.0 + config.node.future_tolerance - 0.01;
  EXPECT_TRUE(node->receive(c));
  EXPECT_EQ(node->counters("odometer").received, 3u);
}

TEST(LocalFilterNode, AFailedFactorisationIsDiagnosedNeverANan) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makePerSensorNode(config, kBeaconSensor);
  node->reset(0.0);
  Contribution<3> bad = freshContribution(config, kOdometerSensor, 0.1, 0, Eigen::Vector3d::Zero());
  bad.Y = -StateMatrix<3>::Identity();  // information not positive definite
  ASSERT_TRUE(node->receive(bad));
  node->assimilate();
  EXPECT_EQ(node->counters(kOdometerSensor).malformed, 1u);
  EXPECT_EQ(node->counters(kOdometerSensor).rejected, 1u);
  EXPECT_EQ(node->stats().last_failure, NumericalFailure::kInformationMatrix);
  EXPECT_STRNE(numericalFailureName(node->stats().last_failure), "none");
  // A node whose covariance became indefinite (here: set so) rejects its reading with a
  // diagnosis instead of producing NaN.
  LocalFilterNode<CommonLayout, PoseObservation<CommonLayout>, 3> broken(
      0, "broken", config.node, ProcessModel<CommonLayout>(), {},
      Eigen::Matrix3d::Identity() * 0.01, StateVector<3>::Zero(), -StateMatrix<3>::Identity());
  broken.reset(0.0);
  SensorReading r;
  r.stamp = 0.1;
  r.z = Eigen::Vector3d(0.1, 0.0, 0.0);
  EXPECT_EQ(broken.observe(r, nullptr), ObservationOutcome::kInvalid);
  EXPECT_EQ(broken.stats().last_failure, NumericalFailure::kInnovationCovariance);
  EXPECT_TRUE(broken.mean().allFinite());
}

TEST(MarginalContribution, TheWoodburyFormEqualsTheMarginalIncrement) {
  // Variant B odometer node: its reading sees the private biases; the sent contribution must
  // be the marginal information increment of (x, y, theta) (3.36-3.37).
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  auto node = makePerSensorNode(config, kOdometerSensor);
  node->reset(0.0);
  node->addControl(0.0, {0.5, 0.1});
  SensorReading r;
  Contribution<3> c;
  for (int k = 1; k <= 5; ++k) {
    r.slot = k;
    r.stamp = 0.1 * k;
    r.z = Eigen::Vector3d(0.05 * k, 0.0, 0.01 * k);
    ASSERT_EQ(node->observe(r, &c), ObservationOutcome::kValidated);
  }
  // Repeat the last step by hand with the eigen-factorised reference.
  auto twin = makePerSensorNode(config, kOdometerSensor);
  twin->reset(0.0);
  twin->addControl(0.0, {0.5, 0.1});
  for (int k = 1; k <= 4; ++k) {
    r.slot = k;
    r.stamp = 0.1 * k;
    r.z = Eigen::Vector3d(0.05 * k, 0.0, 0.01 * k);
    twin->observe(r, nullptr);
  }
  twin->advanceTo(0.5);
  StateVector<3> prior_mean;
  StateMatrix<3> prior_cov;
  for (int i = 0; i < 3; ++i) {
    prior_mean(i) = twin->stateValue(i);
    for (int j = 0; j < 3; ++j) prior_cov(i, j) = twin->stateCovariance(i, j);
  }
  r.slot = 5;
  r.stamp = 0.5;
  r.z = Eigen::Vector3d(0.25, 0.0, 0.05);
  twin->observe(r, nullptr);
  StateVector<3> post_mean;
  StateMatrix<3> post_cov;
  for (int i = 0; i < 3; ++i) {
    post_mean(i) = twin->stateValue(i);
    for (int j = 0; j < 3; ++j) post_cov(i, j) = twin->stateCovariance(i, j);
  }
  Contribution<3> reference;
  ASSERT_TRUE(
      fillMarginalContribution<3>(prior_mean, prior_cov, post_mean, post_cov, 1u << 2, reference));
  // Two algebraically equal forms of a 3 x 3 increment from P(0) = 1000 I: equal to rounding.
  EXPECT_LT((c.Y - reference.Y).norm(), 1e-8 * reference.Y.norm());
  EXPECT_LT((c.X - reference.X).norm(), 1e-8 * reference.X.norm());
  EXPECT_EQ(c.H.rows(), 3);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
