#include "fusion_core/state/node_factory.h"

#include <gtest/gtest.h>

#include <random>

namespace fusion_core {
namespace state {
namespace {

StateFusionConfig velocityRobot() {
  StateFusionConfig config = StateFusionConfig::thesisDefaults();
  config.robot.layout = StateLayoutChoice::kVelocity;
  return config;
}

TEST(NodeFactory, BuildsEveryModelItsLayoutCanMeasure) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  for (unsigned mask = 1; mask <= 7; ++mask) {
    MeasurementSpec pose{MeasurementKind::kPlanarPose, mask, Eigen::Vector2d::Zero()};
    EXPECT_EQ(makeUnicycleNode(config, "pose", pose)->stateDim(), 3);
    EXPECT_EQ(makeVelocityNode(config, "pose", pose)->stateDim(), 5);
    EXPECT_EQ(measurementDim(pose), countBits(mask));
  }
  const MeasurementSpec yaw_rate{MeasurementKind::kYawRate, 0u, Eigen::Vector2d::Zero()};
  const MeasurementSpec twist{MeasurementKind::kBodyVelocity, kBodySpeedAndYawRate,
                              Eigen::Vector2d::Zero()};
  EXPECT_THROW(makeUnicycleNode(config, "gyro", yaw_rate), ConfigError);  // a control input there
  EXPECT_THROW(makeUnicycleNode(config, "odom", twist), ConfigError);
  EXPECT_EQ(makeVelocityNode(config, "gyro", yaw_rate)->stateDim(), 5);
  EXPECT_EQ(makeVelocityNode(config, "odom", twist)->stateDim(), 5);
  EXPECT_THROW(makeVelocityNode(config, "odom", {MeasurementKind::kBodyVelocity, 4u}), ConfigError);
  EXPECT_THROW(makeUnicycleNode(config, "pose", {MeasurementKind::kPlanarPose, 0u}), ConfigError);
  EXPECT_EQ(
      makeUnicycleNode(config, "gnss", {MeasurementKind::kGnssPosition, 0u, {0.3, 0.0}})->name(),
      "gnss");
}

TEST(NodeFactory, PerReadingCovarianceDecidesTheWeight) {
  const StateFusionConfig config = StateFusionConfig::thesisDefaults();
  const MeasurementSpec spec{MeasurementKind::kPlanarPose, kPoseX | kPoseY};
  auto precise = makeUnicycleNode(config, "a", spec);
  auto vague = makeUnicycleNode(config, "b", spec);
  SensorReading r;
  r.stamp = 0.0;
  r.z = Eigen::Vector2d(0.5, 0.0);
  r.R = Eigen::Matrix2d::Identity() * 0.01;
  precise->reset(0.0);
  vague->reset(0.0);
  ASSERT_EQ(precise->observe(r, nullptr), ObservationOutcome::kValidated);
  r.R = Eigen::Matrix2d::Identity() * 1.0;
  ASSERT_EQ(vague->observe(r, nullptr), ObservationOutcome::kValidated);
  // P(0) = 1 m^2: the reading pulls the estimate by P / (P + R).
  EXPECT_NEAR(precise->stateValue(0), 0.5 * 1.0 / 1.01, 1e-12);
  EXPECT_NEAR(vague->stateValue(0), 0.5 * 0.5, 1e-12);
  // No covariance in the reading: the fixed R (0.01), counted.
  r.R.resize(0, 0);
  r.stamp = 0.1;
  ASSERT_EQ(vague->observe(r, nullptr), ObservationOutcome::kValidated);
  EXPECT_EQ(vague->stats().noise_fallback, 1u);
  // Not a covariance: rejected, counted and diagnosed.
  r.stamp = 0.2;
  r.R = (Eigen::Matrix2d() << 0.1, 0.2, 0.2, 0.1).finished();
  EXPECT_EQ(vague->observe(r, nullptr), ObservationOutcome::kInvalid);
  EXPECT_EQ(vague->stats().bad_covariance, 1u);
  EXPECT_EQ(vague->stats().last_failure, NumericalFailure::kMeasurementNoise);
  EXPECT_TRUE(std::isfinite(vague->stateValue(0)));
}

// A robot that is not the thesis's: odometry twist, a yaw-rate gyro and GNSS, each its own
// node in the velocity layout, no fusion centre. The fused position stays within the GNSS
// noise while dead reckoning on the twist alone drifts.
TEST(NodeFactory, TwistGyroAndGnssNodesLocaliseTogether) {
  const StateFusionConfig config = velocityRobot();
  auto odom =
      makeVelocityNode(config, "odom", {MeasurementKind::kBodyVelocity, kBodySpeedAndYawRate});
  auto gyro = makeVelocityNode(config, "imu", {MeasurementKind::kYawRate, 0u});
  auto gnss = makeVelocityNode(config, "gnss", {MeasurementKind::kGnssPosition, 0u});
  auto alone = makeVelocityNode(config, "odom_alone",
                                {MeasurementKind::kBodyVelocity, kBodySpeedAndYawRate});
  std::vector<FusionNode<5>*> network{odom.get(), gyro.get(), gnss.get()};
  for (FusionNode<5>* n : network) n->reset(0.0);
  alone->reset(0.0);
  LocalEnuFrame frame;
  const GeodeticPoint origin{40.4, -3.7, 600.0};
  std::mt19937 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  double x = 0.0, y = 0.0, theta = 0.0;
  const double dt = 0.1;
  for (int k = 1; k <= 600; ++k) {
    const double v = 1.0, w = k < 300 ? 0.1 : -0.05;
    x += v * dt * std::cos(theta + 0.5 * w * dt);
    y += v * dt * std::sin(theta + 0.5 * w * dt);
    theta += w * dt;
    const double t = k * dt;
    std::vector<Contribution<5>> sent(3);
    SensorReading twist;
    twist.slot = k;
    twist.stamp = t;
    twist.z = Eigen::Vector2d(v * 1.03 + 0.01 * unit(rng), w + 0.01 + 0.005 * unit(rng));
    twist.R = Eigen::Vector2d(1e-4, 2.5e-5).asDiagonal();
    odom->observe(twist, &sent[0]);
    alone->observe(twist, nullptr);
    SensorReading rate;
    rate.slot = k;
    rate.stamp = t + 0.002;
    rate.z = MeasurementVector::Constant(1, w + 0.002 * unit(rng));
    rate.R = MeasurementMatrix::Constant(1, 1, 4e-6);
    gyro->observe(rate, &sent[1]);
    bool have_fix = false;
    if (k % 10 == 0) {  // 1 Hz fixes, sigma 0.5 m
      if (!frame.hasDatum()) frame.setDatum(origin);
      GeodeticPoint fix;
      frame.toGeodetic(Eigen::Vector3d(x + 0.5 * unit(rng), y + 0.5 * unit(rng), 0.0), fix);
      const double cov[9] = {0.25, 0, 0, 0, 0.25, 0, 0, 0, 1.0};
      SensorReading g;
      g.slot = k;
      g.stamp = t + 0.004;
      ASSERT_TRUE(gnssReading(frame, fix, cov, g));
      have_fix = gnss->observe(g, &sent[2]) == ObservationOutcome::kValidated;
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i == j || (j == 2 && !have_fix) || sent[j].H.rows() == 0) continue;
        network[i]->receive(sent[j], t + 0.01);
      }
    }
    for (FusionNode<5>* n : network) n->assimilate();
  }
  const Eigen::Vector2d truth(x, y);
  for (FusionNode<5>* n : network) {
    const CommonEstimate e = n->estimate();
    EXPECT_LT((e.mean.head<2>() - truth).norm(), 1.0) << n->name();
    EXPECT_LT(e.covariance(0, 0), 0.5) << n->name();
    EXPECT_EQ(n->stats().numerical_failures, 0u);
  }
  const double alone_error = (alone->estimate().mean.head<2>() - truth).norm();
  EXPECT_GT(alone_error, 3.0 * (odom->estimate().mean.head<2>() - truth).norm());
  EXPECT_GT(odom->counters("gnss").validated, 50u);
  EXPECT_GT(gnss->counters("imu").validated, 500u);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
