#include "fusion_core/environment/cell_network.h"

#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/forgetting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fusion_core::environment {
namespace {

// The maps' compact store of the same cell, in double precision (accumulateLogRatio /
// messageFromLogRatio are the double forms of the float hot-path functions).
struct CompactCell {
  double prior = 0.5;
  std::vector<double> log_ratio;
  std::vector<Reliability> reliability;
  double belief() const {
    std::vector<CellMessage> m;
    for (std::size_t k = 0; k < log_ratio.size(); ++k)
      m.push_back(messageFromLogRatio(log_ratio[k], reliability[k]));
    return environment::belief(prior, m.data(), static_cast<int>(m.size()));
  }
};

Reliability randomReliability(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const float false_alarm = static_cast<float>(0.45 * u(rng));
  const float hit = static_cast<float>(0.55 + 0.45 * u(rng));
  return {hit, false_alarm};
}

// The compact functions of cell_belief.h give the polytree's belief over random sequences of
// readings, CPT changes and both forgetting factors (to 1e-12).
TEST(CellNetwork, CompactFormEqualsThePolytree) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int sensors = 1 + trial % 3;
    const double bound = trial % 4 == 0 ? INFINITY : kDefaultEvidenceBound;
    const double prior = 0.05 + 0.9 * u(rng);
    CellNetwork net(prior, bound);
    CompactCell compact{prior, std::vector<double>(sensors, 0.0),
                        std::vector<Reliability>(sensors, kUninformative)};
    for (int k = 0; k < sensors; ++k) net.addSensor("s" + std::to_string(k));
    const ForgettingMatrix m = ForgettingMatrix::fromStayProbability(0.5 + 0.5 * u(rng));
    for (int step = 0; step < 60; ++step) {
      const int k = static_cast<int>(rng() % sensors);
      const double action = u(rng);
      if (action < 0.7) {
        const Likelihood reading{0.05 + u(rng), 0.05 + u(rng)};
        const Reliability r = randomReliability(rng);
        ASSERT_TRUE(net.observe(k, reading, r));
        const double before = compact.log_ratio[k];
        compact.log_ratio[k] = accumulateLogRatio(before, reading, bound);
        compact.reliability[k] = reliabilityAfterReading(before, compact.log_ratio[k], reading,
                                                         compact.reliability[k], r);
      } else if (action < 0.85) {
        net.forgetSensor(k, m);
        compact.log_ratio[k] = forgetEvidenceLogRatio(compact.log_ratio[k], m);
      } else {
        net.forgetPrior(m);
        compact.prior = environment::forgetPrior(compact.prior, m);
      }
      ASSERT_NEAR(net.belief(), compact.belief(), 1e-12) << "trial " << trial << " step " << step;
      ASSERT_NEAR(net.logRatio(k), compact.log_ratio[k], 1e-9);
    }
  }
}

// The float hot path is the double form rounded to float: same belief to float precision.
TEST(CellNetwork, FloatStoreFollowsTheReference) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  CellNetwork net(0.5);
  const int s = net.addSensor("sonar");
  float l = 0.0f;
  Reliability r = kUninformative;
  for (int step = 0; step < 200; ++step) {
    const Likelihood reading{0.05 + u(rng), 0.05 + u(rng)};
    const float before = l;
    l = accumulate(l, reading);
    const Reliability current = randomReliability(rng);
    net.observe(s, reading, current);
    r = reliabilityAfterReading(before, l, reading, r, current);
    const CellMessage m = message(l, r);
    EXPECT_NEAR(belief(0.5, &m, 1), net.belief(), 1e-6);
  }
}

TEST(CellNetwork, PiMessagesAndSensorBeliefs) {
  CellNetwork net(0.7);
  const int sonar = net.addSensor("sonar");
  const int vision = net.addSensor("vision");
  const Reliability rs{0.9f, 0.1f}, rv{0.7f, 0.3f};
  net.observe(sonar, {0.8, 0.2}, rs);
  net.observe(vision, {0.3, 0.6}, rv);
  const auto ls = net.lambdaMessage(sonar);
  const auto lv = net.lambdaMessage(vision);
  // pi_j(x) = pi(x) lambda_k(x), k != j (A.17).
  const auto pv = net.piMessage(vision);
  const double occ = 0.7 * ls[0], free = 0.3 * ls[1];
  EXPECT_NEAR(pv[0], occ / (occ + free), 1e-12);
  // Sensor belief: alpha Lambda(s) sum_x M(s|x) pi_j(x).
  const double lam = net.accumulated(vision);
  const double plus = lam * (0.7 * pv[0] + 0.3 * pv[1]);
  const double minus = (1 - lam) * (0.3 * pv[0] + 0.7 * pv[1]);
  EXPECT_NEAR(net.sensorBelief(vision), plus / (plus + minus), 1e-6);  // CPT stored as float
  // Belief = alpha pi lambda_s lambda_v.
  const double bo = 0.7 * ls[0] * lv[0], bf = 0.3 * ls[1] * lv[1];
  EXPECT_NEAR(net.belief(), bo / (bo + bf), 1e-12);
}

TEST(CellNetwork, SensorsAreAddedAndRemovedAtRunTime) {
  CellNetwork both(0.5), sonar_only(0.5);
  const int s1 = both.addSensor("sonar");
  const int v1 = both.addSensor("vision");
  const int s2 = sonar_only.addSensor("sonar");
  both.observe(s1, {0.7, 0.2}, {0.9f, 0.1f});
  sonar_only.observe(s2, {0.7, 0.2}, {0.9f, 0.1f});
  both.observe(v1, {0.2, 0.7}, {0.8f, 0.2f});
  EXPECT_LT(both.belief(), sonar_only.belief());
  both.removeSensor(v1);
  EXPECT_FALSE(both.hasSensor(v1));
  EXPECT_NEAR(both.belief(), sonar_only.belief(), 1e-15);
  const int v2 = both.addSensor("vision again");  // a fresh sensor brings no evidence
  EXPECT_NEAR(both.belief(), sonar_only.belief(), 1e-15);
  EXPECT_DOUBLE_EQ(both.accumulated(v2), 0.5);
  EXPECT_THROW(both.observe(v1, {0.7, 0.2}, {0.9f, 0.1f}), std::invalid_argument);
}

// Claim 5 on the cell network: a constant reading (1, 1) or (0.4, 0.4) changes nothing.
TEST(CellNetwork, NeutralReadingsChangeNothing) {
  CellNetwork net(0.3);
  const int s = net.addSensor("sonar");
  const Reliability r{0.9f, 0.1f};
  net.observe(s, {0.7, 0.2}, r);
  const double before = net.belief();
  net.observe(s, {1.0, 1.0}, r);
  net.observe(s, {0.4, 0.4}, r);
  EXPECT_NEAR(net.belief(), before, 1e-15);
}

TEST(CellNetwork, BadInput) {
  EXPECT_THROW(CellNetwork(1.5), std::invalid_argument);
  EXPECT_THROW(CellNetwork(std::nan("")), std::invalid_argument);
  EXPECT_THROW(CellNetwork(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(CellNetwork(0.5, std::nan("")), std::invalid_argument);
  CellNetwork net;
  const int s = net.addSensor("sonar");
  EXPECT_FALSE(net.observe(s, {std::nan(""), 0.2}, {0.9f, 0.1f}));
  EXPECT_FALSE(net.observe(s, {0.7, -0.2}, {0.9f, 0.1f}));
  EXPECT_DOUBLE_EQ(net.belief(), 0.5);
  EXPECT_THROW(net.setPrior(-0.1), std::invalid_argument);
  EXPECT_THROW(net.removeSensor(7), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
