#include "fusion_core/state/best_estimate_selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fusion_core {
namespace state {
namespace {

PlanarEstimate estimate(const std::string& node, double stamp, double variance, double x = 0.0) {
  PlanarEstimate e;
  e.node = node;
  e.stamp = stamp;
  e.mean = Eigen::Vector3d(x, 0.0, 0.0);
  e.covariance = Eigen::Matrix3d::Identity() * variance;
  return e;
}

TEST(SelectMinDeterminant, PicksTheSmallestErrorEllipsoid) {
  std::vector<PlanarEstimate> v{estimate("compass", 1, 0.5), estimate("beacons", 1, 0.1),
                                estimate("odometry", 1, 0.3)};
  ASSERT_TRUE(selectMinDeterminant(v).has_value());
  EXPECT_EQ(*selectMinDeterminant(v), 1u);
}

TEST(SelectMinDeterminant, UsesTheDeterminantNotTheTrace) {
  // a: trace 3.0, det 0.5^2 * 2 = 0.5 ; b: trace 2.4, det 0.8^3 = 0.512
  PlanarEstimate a = estimate("a", 1, 1.0);
  a.covariance.diagonal() << 0.5, 0.5, 2.0;
  PlanarEstimate b = estimate("b", 1, 0.8);
  EXPECT_EQ(*selectMinDeterminant({b, a}), 1u);
}

TEST(SelectMinDeterminant, SkipsUnusableEstimates) {
  PlanarEstimate nan = estimate("nan", 1, 0.01);
  nan.mean.x() = std::numeric_limits<double>::quiet_NaN();
  PlanarEstimate indefinite = estimate("indefinite", 1, 0.01);
  indefinite.covariance(2, 2) = -1.0;  // negative determinant would otherwise win
  PlanarEstimate asymmetric = estimate("asymmetric", 1, 0.01);
  asymmetric.covariance(0, 1) = 0.005;
  EXPECT_FALSE(isUsable(nan));
  EXPECT_FALSE(isUsable(indefinite));
  EXPECT_FALSE(isUsable(asymmetric));
  EXPECT_EQ(*selectMinDeterminant({nan, indefinite, asymmetric, estimate("ok", 1, 1.0)}), 3u);
  EXPECT_FALSE(selectMinDeterminant({nan, indefinite}).has_value());
}

TEST(BestEstimateSelector, KeepsTheLatestEstimatePerNode) {
  BestEstimateSelector selector(2.0);
  EXPECT_TRUE(selector.offer(estimate("compass", 1.0, 0.1, 1.0)));
  EXPECT_TRUE(selector.offer(estimate("compass", 2.0, 0.4, 2.0)));
  EXPECT_TRUE(selector.offer(estimate("beacons", 2.0, 0.2, 3.0)));
  ASSERT_TRUE(selector.best().has_value());
  EXPECT_EQ(selector.best()->node, "beacons");
  EXPECT_EQ(selector.nodes(), 2u);
}

TEST(BestEstimateSelector, RejectsStampsFromThePastAndCountsThem) {
  BestEstimateSelector selector(2.0);
  EXPECT_TRUE(selector.offer(estimate("compass", 5.0, 0.3, 1.0)));
  EXPECT_FALSE(selector.offer(estimate("compass", 4.0, 0.01, 9.0)));
  EXPECT_EQ(selector.rejected(), 1u);
  EXPECT_DOUBLE_EQ(selector.best()->mean.x(), 1.0);
}

TEST(BestEstimateSelector, ANodeThatStoppedSendingIsNotSelected) {
  BestEstimateSelector selector(1.0);
  selector.offer(estimate("beacons", 1.0, 0.01));
  selector.offer(estimate("odometry", 5.0, 0.5));
  EXPECT_EQ(selector.best()->node, "odometry");
}

TEST(BestEstimateSelector, NothingUsableMeansNoSelection) {
  BestEstimateSelector selector(1.0);
  EXPECT_FALSE(selector.best().has_value());
  PlanarEstimate bad = estimate("x", 1.0, 0.1);
  bad.covariance(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(selector.offer(bad));
  EXPECT_FALSE(selector.best().has_value());
}

TEST(Bhattacharyya, DistanceOfGaussians) {
  const Eigen::Matrix3d s = Eigen::Matrix3d::Identity() * 0.04;
  EXPECT_NEAR(bhattacharyyaDistance(Eigen::Vector3d::Zero(), s, Eigen::Vector3d::Zero(), s), 0.0,
              1e-12);
  // Same covariance: Mahalanobis / 8.
  EXPECT_NEAR(bhattacharyyaDistance(Eigen::Vector3d(0.4, 0, 0), s, Eigen::Vector3d::Zero(), s),
              0.16 / 0.04 / 8.0, 1e-12);
  // Same mean, covariances 1 and 4 (1-D each axis): 1/2 ln(2.5 / 2) per axis.
  EXPECT_NEAR(bhattacharyyaDistance(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                                    Eigen::Vector3d::Zero(), 4.0 * Eigen::Matrix3d::Identity()),
              1.5 * std::log(1.25), 1e-12);
  // Headings across the seam are close.
  EXPECT_LT(bhattacharyyaDistance(Eigen::Vector3d(0, 0, M_PI - 0.01), s,
                                  Eigen::Vector3d(0, 0, -M_PI + 0.01), s),
            0.01);
}

TEST(SelectBhattacharyya, ResistsAConfidentOutlierThatMinDetWouldPick) {
  std::vector<PlanarEstimate> v{estimate("compass", 1, 0.02, 1.00),
                                estimate("beacons", 1, 0.03, 1.02),
                                estimate("odometry", 1, 0.0001, 3.0)};  // wrong, tiny P
  EXPECT_EQ(*selectMinDeterminant(v), 2u);
  EXPECT_NE(*selectBhattacharyya(v), 2u);
  const auto ref = mixtureReference(v);
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ref->mean.x(), (1.0 + 1.02 + 3.0) / 3.0, 1e-12);
  BestEstimateSelector selector(1.0, EstimateSelection::kBhattacharyya);
  for (const auto& e : v) selector.offer(e);
  EXPECT_NE(selector.best()->node, "odometry");
}

TEST(SelectBhattacharyya, WithAgreeingNodesPrefersTheMajority) {
  // Three agreeing nodes: the one nearest the mixture wins even if another is more precise.
  std::vector<PlanarEstimate> v{estimate("a", 1, 0.05, 0.0), estimate("b", 1, 0.05, 0.02),
                                estimate("c", 1, 0.01, 0.4)};
  EXPECT_EQ(*selectMinDeterminant(v), 2u);
  EXPECT_NE(*selectBhattacharyya(v), 2u);
  EXPECT_FALSE(selectBhattacharyya({}).has_value());
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
