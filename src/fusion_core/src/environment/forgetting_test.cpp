#include "fusion_core/environment/forgetting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fusion_core::environment {
namespace {

// Claim 1: tau0 = 5.85 s at 0.3 s gives M_x = [[0.95, 0.05], [0.05, 0.95]] (4.26).
TEST(Forgetting, ThesisMatrix) {
  const ForgettingMatrix m = ForgettingMatrix::fromTimeConstant(5.85, 0.3);
  EXPECT_NEAR(m.stay, 0.95, 5e-5);
  EXPECT_NEAR(1.0 - m.stay, 0.05, 5e-5);
}

TEST(Forgetting, InfiniteTimeConstantIsTheIdentity) {
  EXPECT_TRUE(ForgettingMatrix::fromTimeConstant(INFINITY, 0.3).isIdentity());
  EXPECT_DOUBLE_EQ(forgetPrior(0.8, ForgettingMatrix::identity()), 0.8);
  EXPECT_EQ(forgetEvidence(1.5f, ForgettingMatrix::identity()), 1.5f);
}

TEST(Forgetting, RejectsBadTimeConstants) {
  EXPECT_THROW(ForgettingMatrix::fromTimeConstant(0.0, 0.3), std::invalid_argument);
  EXPECT_THROW(ForgettingMatrix::fromTimeConstant(-1.0, 0.3), std::invalid_argument);
  EXPECT_THROW(ForgettingMatrix::fromTimeConstant(std::nan(""), 0.3), std::invalid_argument);
  EXPECT_THROW(ForgettingMatrix::fromTimeConstant(5.0, -0.3), std::invalid_argument);
  EXPECT_THROW(ForgettingMatrix::fromStayProbability(0.3), std::invalid_argument);
}

TEST(Forgetting, LongElapsedTimesStopAtTotalIgnorance) {
  EXPECT_DOUBLE_EQ(ForgettingMatrix::fromTimeConstant(1.0, 100.0).stay, 0.5);
  EXPECT_DOUBLE_EQ(forgetPrior(0.9, ForgettingMatrix::fromTimeConstant(1.0, 100.0)), 0.5);
}

TEST(Forgetting, EvidenceForgettingMatchesTheNormalisedVectorForm) {
  const ForgettingMatrix m = ForgettingMatrix::fromStayProbability(0.95);
  for (double l : {-5.0, -1.0, 0.0, 0.3, 2.9}) {
    const double p = 1.0 / (1.0 + std::exp(-l));
    const double occ = 0.95 * p + 0.05 * (1.0 - p);
    const double free = 0.05 * p + 0.95 * (1.0 - p);
    EXPECT_NEAR(forgetEvidenceLogRatio(l, m), std::log(occ / free), 1e-12) << l;
  }
  // Saturated evidence (1, 0) becomes (0.95, 0.05).
  EXPECT_NEAR(forgetEvidenceLogRatio(INFINITY, m), std::log(19.0), 1e-9);
}

TEST(Forgetting, RepeatedMatchesTheMatrixPower) {
  const ForgettingMatrix m = ForgettingMatrix::fromStayProbability(0.95);
  double p = 0.8;
  for (int i = 0; i < 10; ++i) p = forgetPrior(p, m);
  EXPECT_NEAR(forgetPrior(0.8, m.repeated(10)), p, 1e-12);
}

TEST(Forgetting, BadProbabilitiesAreANoOp) {
  const ForgettingMatrix m = ForgettingMatrix::fromStayProbability(0.95);
  EXPECT_TRUE(std::isnan(forgetPrior(std::nan(""), m)));
  EXPECT_DOUBLE_EQ(forgetPrior(1.5, m), 1.5);
  EXPECT_TRUE(std::isnan(forgetEvidenceLogRatio(std::nan(""), m)));
}

}  // namespace
}  // namespace fusion_core::environment
