#include "fusion_nodes/state/state_filter.h"

#include <fusion_core/state/observation_models.h>
#include <fusion_core/state/state_layout.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fusion_nodes {
namespace {
namespace fc = fusion_core::state;

fc::NodeSpec spec(const std::string& name, const std::string& model,
                  fc::LayoutId layout = fc::LayoutId::kThesisShared) {
  fc::NodeSpec s;
  s.name = name;
  s.measurement = fc::parseMeasurementModel(model);
  s.layout = layout;
  s.process.noise_scaling = fc::NoiseScaling::kDt;
  s.process_noise = {{"x", 0.01}, {"y", 0.01}, {"theta", 0.001}};
  s.variance.assign(static_cast<std::size_t>(fc::measurementDim(s.measurement)), 0.01);
  s.initial_pose = Eigen::Vector3d(1.0, 2.0, 0.3);
  s.initial_covariance = Eigen::Vector3d(0.5, 0.5, 0.1).asDiagonal();
  s.default_variance = 0.5;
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
  for (fc::LayoutId layout :
       {fc::LayoutId::kThesisShared, fc::LayoutId::kCommon, fc::LayoutId::kVelocity}) {
    auto beacons = makeStateFilter(spec("beacons", "pose", layout));
    auto imu = makeStateFilter(spec("imu", "yaw", layout));
    beacons->reset(10.0);
    imu->reset(10.0);
    fusion_msgs::InformationContribution msg;
    bool send = false;
    ASSERT_EQ(beacons->observe(reading(10.0, {1.2, 1.9, 0.35}), &msg, &send),
              fc::ObservationOutcome::kValidated);
    ASSERT_TRUE(send);
    EXPECT_EQ(msg.sender, "beacons");
    EXPECT_EQ(msg.layout, fc::layoutName(layout));
    EXPECT_EQ(msg.state_dim, beacons->exchangedDim());
    ASSERT_EQ(msg.reference.size(), static_cast<std::size_t>(beacons->exchangedDim()));
    EXPECT_DOUBLE_EQ(msg.reference[0], 1.0);  // the sender's prior

    ASSERT_EQ(imu->receive(msg, 10.0), ReceiveOutcome::kQueued);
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
  auto shared = makeStateFilter(spec("beacons", "pose"));
  auto common = makeStateFilter(spec("imu", "yaw", fc::LayoutId::kCommon));
  shared->reset(1.0);
  common->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = false;
  common->observe(reading(1.0, {0.31}), &msg, &send);
  ASSERT_TRUE(send);
  EXPECT_EQ(shared->receive(msg, 1.0), ReceiveOutcome::kWrongLayout);
  // Same name but the wrong dimension is refused too.
  msg.layout = fc::layoutName(fc::LayoutId::kThesisShared);
  EXPECT_EQ(shared->receive(msg, 1.0), ReceiveOutcome::kWrongLayout);
  const auto peers = shared->peers();
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(peers[0].wrong_layout, 2u);
  EXPECT_EQ(peers[0].counters.received, 0u);  // the core never saw them
}

TEST(StateFilter, MalformedOwnAndSurplusSendersAreRefused) {
  auto beacons = makeStateFilter(spec("beacons", "pose"));
  auto odometry = makeStateFilter(spec("odometry", "odometer"));
  beacons->reset(1.0);
  odometry->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = false;
  beacons->observe(reading(1.0, {1.0, 2.0, 0.3}), &msg, &send);
  ASSERT_TRUE(send);
  EXPECT_EQ(beacons->receive(msg, 1.0), ReceiveOutcome::kOwn);

  auto bad = msg;
  bad.observation_matrix.pop_back();
  EXPECT_EQ(odometry->receive(bad, 1.0), ReceiveOutcome::kMalformed);
  bad = msg;
  bad.information_vector[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(odometry->receive(bad, 1.0), ReceiveOutcome::kMalformed);
  bad = msg;
  bad.measurement_dim = 0;
  EXPECT_EQ(odometry->receive(bad, 1.0), ReceiveOutcome::kMalformed);
  EXPECT_EQ(odometry->peers()[0].malformed, 3u);

  bad = msg;
  bad.sender.clear();
  EXPECT_EQ(odometry->receive(bad, 1.0), ReceiveOutcome::kMalformed);

  // Any number of peers, each accounted by name.
  for (int i = 0; i < 20; ++i) {
    msg.sender = "peer" + std::to_string(i);
    EXPECT_EQ(odometry->receive(msg, 1.0), ReceiveOutcome::kQueued) << i;
  }
  odometry->assimilate();
  EXPECT_EQ(odometry->peers().size(), 21u);  // beacons and 20 peers
  // A contribution stamped beyond the receiver's clock + future_tolerance is refused.
  msg.sender = "peer0";
  msg.header.stamp.fromSec(1.0 + odometry->spec().options.future_tolerance + 1.0);
  EXPECT_EQ(odometry->receive(msg, 1.0), ReceiveOutcome::kFuture);
  EXPECT_EQ(odometry->stats().future, 1u);
}

TEST(StateFilter, AReadingFarFromThePredictionIsRejectedAndNotSent) {
  auto beacons = makeStateFilter(spec("beacons", "pose"));
  beacons->reset(1.0);
  fusion_msgs::InformationContribution msg;
  bool send = true;
  EXPECT_EQ(beacons->observe(reading(1.1, {9.0, -5.0, 0.3}), &msg, &send),
            fc::ObservationOutcome::kInternalRejected);
  EXPECT_FALSE(send);
  EXPECT_EQ(beacons->stats().internal_rejected, 1u);
}

TEST(StateFilter, BeaconRangesLocaliseFromTheirGeometry) {
  fc::NodeSpec s = spec("beacons", "beacon_ranges");
  fc::BeaconGeometry& geometry = s.measurement.beacons;
  geometry.receivers = {Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d(0.0, -0.3)};
  geometry.emitters = {Eigen::Vector2d(0.3, 7.7), Eigen::Vector2d(11.7, 0.3)};
  geometry.height = 0.75;
  s.variance = {0.0004, 0.0004, 0.0004, 0.0004};
  auto filter = makeStateFilter(s);
  filter->reset(0.0);
  const Eigen::Vector3d truth(1.5, 1.7, 0.25);  // 0.5 m and 3 deg from the prior
  fc::BeaconRangeObservation<fc::SharedLayout> model;
  model.geometry = geometry;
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
  fc::NodeSpec s = spec("compass", "compass");
  s.variance = {0.01, 0.01};
  EXPECT_THROW(makeStateFilter(s), fc::ConfigError);
  s.variance = {0.0};
  EXPECT_THROW(makeStateFilter(s), fc::ConfigError);
  s = spec("compass", "compass");
  s.initial_covariance(0, 0) = -1.0;
  EXPECT_THROW(makeStateFilter(s), fc::ConfigError);
  // The thesis's compass has its lag state only in the thesis's layouts; a rate is a state
  // of the velocity layout only.
  EXPECT_THROW(makeStateFilter(spec("compass", "compass", fc::LayoutId::kVelocity)),
               fc::ConfigError);
  EXPECT_THROW(makeStateFilter(spec("gyro", "yaw_rate", fc::LayoutId::kCommon)), fc::ConfigError);
  s = spec("gnss", "gnss", fc::LayoutId::kVelocity);
  s.covariance.floor_variance = Eigen::Vector3d(1.0, 1.0, 1.0);  // three values for z of two
  EXPECT_THROW(makeStateFilter(s), fc::ConfigError);
  EXPECT_THROW(fc::parseMeasurementModel("sonar"), fc::ConfigError);
  EXPECT_THROW(fc::parseExchangedLayout("shared"), fc::ConfigError);
  EXPECT_EQ(fc::parseMeasurementModel("beacon_ranges").kind, fc::MeasurementKind::kBeaconRanges);
  EXPECT_EQ(fc::measurementModelName(fc::parseMeasurementModel("odometer")), "odometer");
  EXPECT_EQ(fc::measurementModelName(fc::parseMeasurementModel("position")), "position");
}

// A robot whose odometry gives a twist: the velocity layout measures it; a yaw rate alone
// updates omega; the reading's own covariance decides its weight when the node says so.
TEST(StateFilter, VelocityLayoutFusesTwistAndReadingCovariance) {
  fc::NodeSpec odom_spec = spec("odom", "body_velocity", fc::LayoutId::kVelocity);
  odom_spec.covariance.source = fc::CovarianceSource::kReading;
  auto odom = makeStateFilter(odom_spec);
  auto gyro = makeStateFilter(spec("gyro", "yaw_rate", fc::LayoutId::kVelocity));
  odom->reset(0.0);
  gyro->reset(0.0);
  EXPECT_EQ(odom->exchangedDim(), 5);
  EXPECT_EQ(odom->stateNames().back(), "omega");
  fusion_msgs::InformationContribution msg;
  bool send = false;
  fc::SensorReading r = reading(0.1, {0.5, 0.1});
  r.R = Eigen::Vector2d(1e-4, 1e-4).asDiagonal();
  ASSERT_EQ(odom->observe(r, &msg, &send), fc::ObservationOutcome::kValidated);
  ASSERT_TRUE(send);
  EXPECT_EQ(msg.layout, "velocity");
  EXPECT_NEAR(odom->state()(3), 0.5, 0.01);  // precise reading: v follows it
  ASSERT_EQ(gyro->receive(msg, 0.1), ReceiveOutcome::kQueued);
  gyro->assimilate();
  EXPECT_NEAR(gyro->state()(3), 0.5, 0.01);

  // The same reading with a vague covariance moves v much less.
  auto vague = makeStateFilter(odom_spec);
  vague->reset(0.0);
  r.R = Eigen::Vector2d(10.0, 10.0).asDiagonal();
  vague->observe(r, &msg, &send);
  EXPECT_LT(vague->state()(3), 0.1);
  // A covariance that is not one is rejected, never used.
  r.R(0, 0) = -1.0;
  EXPECT_EQ(vague->observe(reading(0.2, {0.5, 0.1}), &msg, &send),
            fc::ObservationOutcome::kValidated);  // no R: the fixed one (counted)
  r.stamp = 0.3;
  EXPECT_EQ(vague->observe(r, &msg, &send), fc::ObservationOutcome::kInvalid);
  EXPECT_EQ(vague->stats().bad_covariance, 1u);
  EXPECT_EQ(vague->stats().noise_fallback, 1u);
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
