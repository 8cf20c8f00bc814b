#include "fusion_core/state/measurement_noise.h"

#include <gtest/gtest.h>

#include <limits>

namespace fusion_core {
namespace state {
namespace {

using R2 = Eigen::Matrix2d;

NoiseOutcome noise(const CovariancePolicy& policy, const MeasurementMatrix& reading, R2& out) {
  Eigen::LLT<R2> llt;
  return effectiveNoise<2>(policy, R2(Eigen::Vector2d(0.5, 0.6).asDiagonal()), reading, out, llt);
}

MeasurementMatrix readingCovariance(double a, double b, double c) {
  MeasurementMatrix m(2, 2);
  m << a, b, b, c;
  return m;
}

TEST(MeasurementNoise, FixedReadingOverrideAndFloor) {
  CovariancePolicy policy;
  R2 R;
  // fixed: the reading's covariance is ignored.
  EXPECT_EQ(noise(policy, readingCovariance(0.1, 0.0, 0.2), R), NoiseOutcome::kOk);
  EXPECT_EQ(R, R2(Eigen::Vector2d(0.5, 0.6).asDiagonal()));
  // reading: used as given, correlations included.
  policy.source = CovarianceSource::kReading;
  EXPECT_EQ(noise(policy, readingCovariance(0.1, 0.05, 0.2), R), NoiseOutcome::kOk);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.05);
  EXPECT_DOUBLE_EQ(R(1, 1), 0.2);
  // reading without one: the fixed R, reported.
  EXPECT_EQ(noise(policy, MeasurementMatrix(), R), NoiseOutcome::kFallback);
  EXPECT_DOUBLE_EQ(R(0, 0), 0.5);
  // override of the second component (NaN keeps the first); its correlation is dropped.
  policy.override_variance = Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.9);
  EXPECT_EQ(noise(policy, readingCovariance(0.1, 0.05, 0.2), R), NoiseOutcome::kOk);
  EXPECT_DOUBLE_EQ(R(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(R(1, 1), 0.9);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.0);
  // floor: a driver's zero variance is raised.
  policy.override_variance.resize(0);
  policy.floor_variance = Eigen::Vector2d(0.01, 0.01);
  EXPECT_EQ(noise(policy, readingCovariance(0.0, 0.0, 0.3), R), NoiseOutcome::kOk);
  EXPECT_DOUBLE_EQ(R(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(R(1, 1), 0.3);
}

TEST(MeasurementNoise, InvalidCovariancesAreRejected) {
  CovariancePolicy policy;
  policy.source = CovarianceSource::kReading;
  R2 R;
  EXPECT_EQ(noise(policy, readingCovariance(0.1, 0.5, 0.1), R), NoiseOutcome::kInvalid);  // not PD
  EXPECT_EQ(noise(policy, readingCovariance(0.0, 0.0, 0.1), R),
            NoiseOutcome::kInvalid);  // singular
  EXPECT_EQ(noise(policy, readingCovariance(std::nan(""), 0.0, 0.1), R), NoiseOutcome::kInvalid);
  MeasurementMatrix asymmetric = readingCovariance(0.1, 0.01, 0.1);
  asymmetric(0, 1) = 0.05;
  EXPECT_EQ(noise(policy, asymmetric, R), NoiseOutcome::kInvalid);
  // A floor makes a singular one usable.
  policy.floor_variance = Eigen::Vector2d(1e-6, 1e-6);
  EXPECT_EQ(noise(policy, readingCovariance(0.0, 0.0, 0.1), R), NoiseOutcome::kOk);
}

TEST(MeasurementNoise, PolicyIsChecked) {
  CovariancePolicy policy;
  EXPECT_EQ(checkCovariancePolicy(policy, 3), "");
  policy.floor_variance = Eigen::Vector2d(0.1, 0.1);
  EXPECT_NE(checkCovariancePolicy(policy, 3), "");
  EXPECT_EQ(checkCovariancePolicy(policy, 2), "");
  policy.floor_variance = Eigen::Vector2d(-0.1, 0.1);
  EXPECT_NE(checkCovariancePolicy(policy, 2), "");
  policy.floor_variance.resize(0);
  policy.override_variance = Eigen::Vector2d(0.0, 0.1);
  EXPECT_NE(checkCovariancePolicy(policy, 2), "");
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
