#include "robot_sim/common/random_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace robot_sim {
namespace {

TEST(RandomStream, SameSeedAndNameGiveTheSameSequence) {
  RandomStream a(42, "compass"), b(42, "compass");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(RandomStream, DifferentNamesOrSeedsGiveDifferentSequences) {
  RandomStream a(42, "compass"), b(42, "beacons"), c(43, "compass");
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    same_ab += x == b.next();
    same_ac += x == c.next();
  }
  EXPECT_EQ(same_ab, 0);
  EXPECT_EQ(same_ac, 0);
}

TEST(RandomStream, GaussianHasTheRequestedMoments) {
  RandomStream r(7, "gauss");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.gaussian(0.5);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.005);
}

TEST(RandomStream, UniformStaysInRangeAndBelowIsUnbiased) {
  RandomStream r(1, "u");
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    counts[r.below(5)]++;
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(GaussMarkov, KeepsItsStationaryDeviationAndCorrelation) {
  RandomStream r(3, "gm");
  GaussMarkov gm(0.2, 1.0);
  gm.start(r);
  const double dt = 0.01;
  const int n = 400000;
  double sum2 = 0, lag_sum = 0, prev = gm.value();
  for (int i = 0; i < n; ++i) {
    const double x = gm.step(dt, r);
    sum2 += x * x;
    lag_sum += x * prev;
    prev = x;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.02);
  // One-step autocorrelation is exp(-dt/tau).
  EXPECT_NEAR(lag_sum / sum2, std::exp(-dt / 1.0), 0.002);
}

TEST(GaussMarkov, WithoutCorrelationTimeIsWhite) {
  RandomStream r(3, "white");
  GaussMarkov gm(1.0, 0.0);
  double lag_sum = 0, sum2 = 0, prev = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = gm.step(0.01, r);
    lag_sum += x * prev;
    sum2 += x * x;
    prev = x;
  }
  EXPECT_NEAR(lag_sum / sum2, 0.0, 0.02);
}

}  // namespace
}  // namespace robot_sim
