#include "fusion_nodes/state/state_filter.h"

#include <fusion_core/state/observation_models.h>
#include <fusion_core/state/state_layout.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fusion_nodes {
namespace {
namespace fc = fusion_core::state;

FilterSpec spec(const std::string& name, MeasurementModel model,
                ExchangedLayout layout = ExchangedLayout::kThesisShared) {
  FilterSpec s;
  s.name = name;
  s.model = model;
  s.layout = layout;
  s.process.noise_scaling = fc::NoiseScaling::kDt;
  s.process_noise = {{"x", 0.01}, {"y", 0.01}, {"theta", 0.001}};
  s.measurement_variance.assign(static_cast<std::size_t>(measurementDim(model)), 0.01);
  s.initial_pose = Eigen::Vector3d(1.0, 2.0, 0.3);
  s.initial_covariance = Eigen::Vector3d(0.5, 0.5, 0.1).asDiagonal();
  s.augmented_variance = 0.5;
  return s;
}

fc::SensorReading reading(double stamp, std::initializer_list<double> z) {
  fc::SensorReading r;
  r.stamp = stamp;
  r.z.resize(static_cast<Eigen::Index>(z.size()));
  int i = 0;
  for (double v : z) r.z(i++) = v;
  return r;
}

// A peer that starts from the same prior and assimilates the sender's contribution at the
// reading's stamp must end where the sender's own update ended: the message carries the
// information exactly (X, Y, H, reference), in either layout.
TEST(StateFilter, APeersAssimilationThroughTheMessageEqualsTheSendersUpdate) {
  for (ExchangedLayout layout : {ExchangedLayout::kThesisShared, ExchangedLayout::kCommon}) {
    auto beacons = makeStateFilter(spec("beacons", MeasurementModel::kPose, layout));
    auto imu = makeStateFilter(spec("imu", MeasurementModel::kYaw, layout));
    beacons->reset(10.0);
    imu->reset(10.0);
    fusion_msgs::InformationContribution msg;
    bool send = false;
    ASSERT_EQ(beacons->observe(reading(10.0, {1.2, 1.9, 0.35}), &msg, &send),
              fc::ObservationOutcome::kValidated);
    ASSERT_TRUE(send);
    EXPECT_EQ(msg.sender, "beacons");
    EXPECT_EQ(msg.layout, layoutName(layout));
    EXPECT_EQ(msg.state_dim, beacons->exchangedDim());
    ASSERT_EQ(msg.reference.size(), static_cast<std::size_t>(beacons->exchangedDim()));
    EXPECT_DOUBLE_EQ(msg.reference[0], 1.0);  // the sender's prior

    ASSERT_EQ(imu->receive(msg), ReceiveOutcome::kQueued);
    imu->assimilate();
    const auto a = beacons->estimate();
    const auto b = imu->estimate();
    EXPECT_TRUE(b.mean.isApprox(a.mean, 1e-9))
        << b.mean.transpose() << " vs " << a.mean.transpose();
    EXPECT_TRUE(b.covariance.isApprox(a.covariance, 1e-9));
    EXPECT_LT(b.covariance(0, 0), 0.5);  // it did learn something

    const auto peers = imu->peers();
    ASSERT_EQ(peers.size(), 1u);
    EXPECT_EQ(peers[0].sender, "beacons");
    EXPECT_EQ(peers[0].counters.received, 1u);
    EXPECT_EQ(peers[0].counters.validated, 1u);
  }
}

TEST(StateFilter, AContributionOfAnotherLayoutIsRefusedAndCounted) {
  auto shared = makeStateFilter(spec("beacons", MeasurementModel::kPose));
  auto common = makeStateFilter(spec("imu", MeasurementModel::kYaw, ExchangedLayout::kCommon));
  shared->reset(1.0);
  common->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = false;
  common->observe(reading(1.0, {0.31}), &msg, &send);
  ASSERT_TRUE(send);
  EXPECT_EQ(shared->receive(msg), ReceiveOutcome::kWrongLayout);
  // Same name but the wrong dimension is refused too.
  msg.layout = layoutName(ExchangedLayout::kThesisShared);
  EXPECT_EQ(shared->receive(msg), ReceiveOutcome::kWrongLayout);
  const auto peers = shared->peers();
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(peers[0].wrong_layout, 2u);
  EXPECT_EQ(peers[0].counters.received, 0u);  // the core never saw them
}

TEST(StateFilter, MalformedOwnAndSurplusSendersAreRefused) {
  auto beacons = makeStateFilter(spec("beacons", MeasurementModel::kPose));
  auto odometry = makeStateFilter(spec("odometry", MeasurementModel::kOdometer));
  beacons->reset(1.0);
  odometry->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = false;
  beacons->observe(reading(1.0, {1.0, 2.0, 0.3}), &msg, &send);
  ASSERT_TRUE(send);
  EXPECT_EQ(beacons->receive(msg), ReceiveOutcome::kOwn);

  auto bad = msg;
  bad.observation_matrix.pop_back();
  EXPECT_EQ(odometry->receive(bad), ReceiveOutcome::kMalformed);
  bad = msg;
  bad.information_vector[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(odometry->receive(bad), ReceiveOutcome::kMalformed);
  bad = msg;
  bad.measurement_dim = 0;
  EXPECT_EQ(odometry->receive(bad), ReceiveOutcome::kMalformed);
  EXPECT_EQ(odometry->peers()[0].malformed, 3u);

  // fusion_core counts pairs in fixed arrays: 7 peers at most; beacons is one already.
  for (int i = 0; i < 6; ++i) {
    msg.sender = "peer" + std::to_string(i);
    EXPECT_EQ(odometry->receive(msg), ReceiveOutcome::kQueued) << i;
  }
  msg.sender = "one_too_many";
  EXPECT_EQ(odometry->receive(msg), ReceiveOutcome::kTooManyPeers);
}

TEST(StateFilter, AReadingFarFromThePredictionIsRejectedAndNotSent) {
  auto beacons = makeStateFilter(spec("beacons", MeasurementModel::kPose));
  beacons->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = true;
  EXPECT_EQ(beacons->observe(reading(1.1, {9.0, -5.0, 0.3}), &msg, &send),
            fc::ObservationOutcome::kInternalRejected);
  EXPECT_FALSE(send);
  EXPECT_EQ(beacons->stats().internal_rejected, 1u);
}

TEST(StateFilter, BeaconRangesLocaliseFromTheirGeometry) {
  FilterSpec s = spec("beacons", MeasurementModel::kBeaconRanges);
  s.beacon_geometry.receivers = {Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d(0.0, -0.3)};
  s.beacon_geometry.emitters = {Eigen::Vector2d(0.3, 7.7), Eigen::Vector2d(11.7, 0.3)};
  s.beacon_geometry.height = 0.75;
  s.measurement_variance = {0.0004, 0.0004, 0.0004, 0.0004};
  auto filter = makeStateFilter(s);
  filter->reset(0.0);
  const Eigen::Vector3d truth(1.5, 1.7, 0.25);  // 0.5 m and 3 deg from the prior
  fc::BeaconRangeObservation<fc::SharedLayout> model;
  model.geometry = s.beacon_geometry;
  fc::StateVector<6> x = fc::StateVector<6>::Zero();
  x.head<3>() = truth;
  fc::Measurement<4> h;
  fc::Jacobian<4, 6> H;
  model.evaluate(x, h, H);
  for (int k = 1; k <= 5; ++k) {
    fusion_msgs::InformationContribution msg;
    bool send = false;
    filter->observe(reading(0.1 * k, {h(0), h(1), h(2), h(3)}), &msg, &send);
  }
  EXPECT_NEAR(filter->estimate().mean.x(), truth.x(), 0.02);
  EXPECT_NEAR(filter->estimate().mean.y(), truth.y(), 0.02);
  EXPECT_NEAR(filter->estimate().mean.z(), truth.z(), 0.02);
}

TEST(StateFilter, SpecErrorsNameTheProblem) {
  FilterSpec s = spec("compass", MeasurementModel::kCompass);
  s.measurement_variance = {0.01, 0.01};
  EXPECT_THROW(makeStateFilter(s), std::invalid_argument);
  s.measurement_variance = {0.0};
  EXPECT_THROW(makeStateFilter(s), std::invalid_argument);
  s = spec("compass", MeasurementModel::kCompass);
  s.initial_covariance(0, 0) = -1.0;
  EXPECT_THROW(makeStateFilter(s), std::invalid_argument);
  EXPECT_THROW(parseMeasurementModel("sonar"), std::invalid_argument);
  EXPECT_THROW(parseExchangedLayout("shared"), std::invalid_argument);
  EXPECT_EQ(parseMeasurementModel("beacon_ranges"), MeasurementModel::kBeaconRanges);
  EXPECT_EQ(std::string(modelName(MeasurementModel::kOdometer)), "odometer");
}

TEST(StateFilter, LayoutsCarryTheirAugmentedStates) {
  auto compass =
      makeStateFilter(spec("compass", MeasurementModel::kCompass, ExchangedLayout::kCommon));
  const auto names = compass->stateNames();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[3], "theta_c");
  EXPECT_DOUBLE_EQ(compass->state()(3), 0.3);  // the lag starts at the initial heading
  EXPECT_EQ(compass->exchangedDim(), 3);
  auto shared = makeStateFilter(spec("odometry", MeasurementModel::kOdometer));
  EXPECT_EQ(shared->stateNames().size(), 6u);
  EXPECT_EQ(shared->exchangedDim(), 6);
}

TEST(CovarianceHealth, DetectsNonFiniteAndIndefinite) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_TRUE(covarianceHealthy(P));
  P(1, 1) = -0.1;
  EXPECT_FALSE(covarianceHealthy(P));
  P(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(covarianceHealthy(P));
  P = Eigen::MatrixXd::Identity(3, 3);
  P(0, 1) = 0.5;  // not symmetric
  EXPECT_FALSE(covarianceHealthy(P));
}

}  // namespace
}  // namespace fusion_nodes
