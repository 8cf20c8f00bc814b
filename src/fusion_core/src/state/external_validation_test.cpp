#include "fusion_core/state/external_validation.h"

#include <gtest/gtest.h>

#include <random>

namespace fusion_core {
namespace state {
namespace {

template <int K>
StateMatrix<K> randomCovariance(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  StateMatrix<K> A;
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) A(i, j) = n(rng);
  return A * A.transpose() + 0.1 * StateMatrix<K>::Identity();
}

template <int K, int M>
Contribution<K> contribution(const Eigen::Matrix<double, M, 1>& z,
                             const Eigen::Matrix<double, M, M>& R,
                             const Eigen::Matrix<double, M, K>& H) {
  Contribution<K> c;
  fillContribution<K, M>(z, R, H, c);
  return c;
}

TEST(NewExternalTest, EqualsTheNisWithSEqualRPlusHPHt) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 2, 6> H;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 6; ++j) H(i, j) = n(rng);  // general full-row-rank H
    const Eigen::Matrix2d R = randomCovariance<2>(rng);
    const Eigen::Vector2d z(n(rng), n(rng));
    const StateMatrix<6> P = randomCovariance<6>(rng);
    StateVector<6> x;
    for (int i = 0; i < 6; ++i) x(i) = 0.1 * n(rng);
    const auto c = contribution<6, 2>(z, R, H);
    const ExternalTestResult r = newExternalTest<6>(c, x, P, 0u);
    ASSERT_TRUE(r.computable);
    const Eigen::Vector2d v = z - H * x;
    const Eigen::Matrix2d S = R + H * P * H.transpose();
    const double nis = v.dot(S.inverse() * v);
    EXPECT_NEAR(r.statistic, nis, 1e-8 * (1.0 + nis));
    EXPECT_EQ(r.dof, 2);
    PseudoMeasurement<6> pm;
    ASSERT_TRUE(reconstructPseudoMeasurement(c, pm));
    EXPECT_TRUE(pm.z.isApprox(z, 1e-9));
    EXPECT_TRUE(pm.R.isApprox(R, 1e-9));
  }
}

TEST(NewExternalTest, IsComputableForTheCompassWhereRaosSIsSingular) {
  std::mt19937 rng(3);
  Eigen::Matrix<double, 1, 6> H;
  H << 0, 0, 0, 1, 0, 0;  // the compass sees theta_c only
  const auto c = contribution<6, 1>(Eigen::Matrix<double, 1, 1>(0.3),
                                    Eigen::Matrix<double, 1, 1>(M_PI / 180.0), H);
  const StateMatrix<6> P = randomCovariance<6>(rng);
  const StateVector<6> x = StateVector<6>::Zero();
  const ExternalTestResult fresh = newExternalTest<6>(c, x, P, (1u << 2) | (1u << 3));
  ASSERT_TRUE(fresh.computable);
  EXPECT_NEAR(fresh.statistic, 0.09 / (M_PI / 180.0 + P(3, 3)), 1e-9);
  EXPECT_FALSE(raoExternalTest<6>(c, x, P, 0u, false).computable);
  EXPECT_FALSE(raoExternalTest<6>(c, x, P, 0u, true).computable);
}

TEST(RaoExternalTest, AgreesWithItsSimplifiedFormForStateSelectionH) {
  std::mt19937 rng(11);
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();  // beacon pose, full state
  const Eigen::Matrix3d R = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  const auto c = contribution<3, 3>(Eigen::Vector3d(1.0, 2.0, 0.1), R, H);
  const StateMatrix<3> P = randomCovariance<3>(rng) * 0.01;
  const StateVector<3> x(1.05, 1.9, 0.12);
  const auto full = raoExternalTest<3>(c, x, P, 1u << 2, false);
  const auto simplified = raoExternalTest<3>(c, x, P, 1u << 2, true);
  ASSERT_TRUE(full.computable);
  ASSERT_TRUE(simplified.computable);
  EXPECT_NEAR(full.statistic, simplified.statistic, 1e-9);
  // With H = I, Rao's test, the new test and the NIS coincide.
  EXPECT_NEAR(full.statistic, newExternalTest<3>(c, x, P, 1u << 2).statistic, 1e-9);
}

TEST(NewExternalTest, WrapsHeadingInnovations) {
  Eigen::Matrix<double, 1, 3> H;
  H << 0, 0, 1;
  const auto c = contribution<3, 1>(Eigen::Matrix<double, 1, 1>(M_PI - 0.01),
                                    Eigen::Matrix<double, 1, 1>(1e-4), H);
  const StateVector<3> x(0, 0, -M_PI + 0.01);  // 0.02 rad away across the seam
  const StateMatrix<3> P = StateMatrix<3>::Identity() * 1e-4;
  const auto r = newExternalTest<3>(c, x, P, 1u << 2);
  EXPECT_NEAR(r.statistic, 0.02 * 0.02 / 2e-4, 1e-6);
}

TEST(MarginalContribution, ReproducesTheCommonBlockInformationIncrement) {
  std::mt19937 rng(5);
  const StateMatrix<3> prior = randomCovariance<3>(rng);
  Eigen::Matrix<double, 1, 3> h;  // an increment of rank 1
  h << 0.2, -0.1, 1.0;
  const StateMatrix<3> post = (prior.inverse() + h.transpose() * h / 0.05).inverse();
  const StateVector<3> xm(1, 2, 3.1);
  // A posterior consistent with the increment: x+ = x- + P+ h^T r, heading across the seam.
  const StateVector<3> step = post * h.transpose() * (0.4 / post.row(2).dot(h));
  StateVector<3> xp = xm + step;
  xp(2) = wrapAngle(xp(2));
  ASSERT_LT(xp(2), 0.0);
  Contribution<3> c;
  ASSERT_TRUE(fillMarginalContribution<3>(xm, prior, xp, post, 1u << 2, c));
  EXPECT_EQ(c.H.rows(), 1);
  EXPECT_TRUE(c.Y.isApprox(h.transpose() * h / 0.05, 1e-8));
  PseudoMeasurement<3> pm;
  ASSERT_TRUE(reconstructPseudoMeasurement(c, pm));
  // Assimilating the reconstruction at the prior gives back the posterior mean.
  StateVector<3> delta = xp - xm;
  delta(2) = wrapAngle(delta(2));
  const StateVector<3> g = c.H.transpose() * (pm.W * (pm.z - c.H * xm));
  EXPECT_TRUE((post * g).isApprox(delta, 1e-8));
}

TEST(Contribution, MalformedDataIsNotReconstructed) {
  Contribution<3> c;
  c.H = ObservationMatrix<3>::Identity(3, 3);
  PseudoMeasurement<3> pm;
  EXPECT_FALSE(reconstructPseudoMeasurement(c, pm));  // Y = 0
  c.Y.setIdentity();
  c.X(0) = std::nan("");
  EXPECT_FALSE(reconstructPseudoMeasurement(c, pm));
  c.X.setZero();
  EXPECT_TRUE(reconstructPseudoMeasurement(c, pm));
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
