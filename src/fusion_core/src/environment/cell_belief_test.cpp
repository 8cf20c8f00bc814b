#include "fusion_core/environment/cell_belief.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fusion_core::environment {
namespace {

TEST(CellBelief, AccumulateAddsTheLogLikelihoodRatio) {
  const float l = accumulate(0.0f, {0.7, 0.2}, INFINITY);
  EXPECT_NEAR(l, std::log(3.5), 1e-6);
  EXPECT_NEAR(accumulate(l, {0.7, 0.2}, INFINITY), 2.0 * std::log(3.5), 1e-6);
  // Only the ratio matters (claim 6).
  EXPECT_NEAR(accumulate(0.0f, {0.35, 0.1}, INFINITY), l, 1e-7);
}

TEST(CellBelief, AccumulateIsBounded) {
  float l = 0.0f;
  for (int i = 0; i < 100; ++i) l = accumulate(l, {0.9, 0.1});
  EXPECT_FLOAT_EQ(l, kDefaultEvidenceBound);
  for (int i = 0; i < 100; ++i) l = accumulate(l, {0.1, 0.9});
  EXPECT_FLOAT_EQ(l, -kDefaultEvidenceBound);
}

TEST(CellBelief, UnusableReadingsLeaveTheEvidenceUnchanged) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(accumulate(0.5f, {nan, 0.2}), 0.5f);
  EXPECT_EQ(accumulate(0.5f, {0.7, -0.2}), 0.5f);
  EXPECT_EQ(accumulate(0.5f, {0.0, 0.2}), 0.5f);
  EXPECT_EQ(accumulate(0.5f, {INFINITY, 0.2}), 0.5f);
}

TEST(CellBelief, MessageIsTheCptTimesTheNormalisedEvidence) {
  const Reliability r{0.9f, 0.2f};
  const double l = std::log(3.0);  // Lambda = (0.75, 0.25)
  const CellMessage m = message(static_cast<float>(l), r);
  EXPECT_NEAR(m.occupied, 0.9 * 0.75 + 0.1 * 0.25, 1e-6);
  EXPECT_NEAR(m.free, 0.2 * 0.75 + 0.8 * 0.25, 1e-6);
  // No evidence: (0.5, 0.5) for any CPT, a constant vector.
  const CellMessage none = message(0.0f, r);
  EXPECT_DOUBLE_EQ(none.occupied, none.free);
}

TEST(CellBelief, BeliefIsTheNormalisedProduct) {
  const CellMessage m[2] = {{0.6, 0.2}, {0.3, 0.3}};
  EXPECT_NEAR(belief(0.5, m, 2), 0.75, 1e-12);
  EXPECT_NEAR(belief(0.8, m, 0), 0.8, 1e-15);
  const double p = belief(0.2, m, 1);
  EXPECT_NEAR(p, 0.2 * 0.6 / (0.2 * 0.6 + 0.8 * 0.2), 1e-12);
}

TEST(CellBelief, ContradictoryCertaintiesLeaveThePrior) {
  const CellMessage m[2] = {{1.0, 0.0}, {0.0, 1.0}};
  EXPECT_DOUBLE_EQ(belief(0.3, m, 2), 0.3);
}

}  // namespace
}  // namespace fusion_core::environment
