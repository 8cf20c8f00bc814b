#include "fusion_core/environment/local_map.h"

#include "fusion_core/environment/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fusion_core::environment {
namespace {

LocalMapParams withForgetting(double tau, double period) {
  LocalMapParams p;
  p.forgetting.time_constant = tau;
  p.forgetting.period = period;
  return p;
}

TEST(LocalMap, AccumulatesExactlyAsTheCellNetwork) {
  const GridGeometry g(0.1);
  LocalMap map(g, LocalMapParams{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lambda(0.05, 1.0);
  std::uniform_real_distribution<float> prob(0.0f, 1.0f);
  const CellIndex cell{-4, 7};
  EXPECT_FALSE(map.observed(cell));
  EXPECT_TRUE(std::isnan(map.messageLogRatio(cell)));
  float reference = 0.0f;
  for (int k = 0; k < 200; ++k) {
    const Likelihood reading{lambda(rng), lambda(rng)};
    float a = prob(rng), b = prob(rng);
    const Reliability reliability{std::max(a, b), std::min(a, b)};
    ASSERT_TRUE(map.assimilate(cell, reading, reliability));
    reference = accumulate(reference, reading);
    ASSERT_FLOAT_EQ(map.evidence(cell), reference);
    // The message is cell_belief.h's message() with the stored (2-byte) reliability.
    const Reliability stored = map.reliability(cell);
    EXPECT_NEAR(stored.hit, reliability.hit, 0.5f / 255.0f + 1e-6f);
    const CellMessage m = message(reference, stored);
    EXPECT_NEAR(map.messageLogRatio(cell), std::log(m.occupied / m.free), 2e-5);
  }
  EXPECT_FALSE(map.assimilate(cell, Likelihood{NAN, 0.2}, Reliability{}));
  EXPECT_FALSE(map.assimilate(cell, Likelihood{0.7, 0.0}, Reliability{}));
  EXPECT_FLOAT_EQ(map.evidence(cell), reference);
}

TEST(LocalMap, TakeChangesReportsTheChangedBoxOnce) {
  const GridGeometry g(0.1);
  LocalMap map(g, LocalMapParams{});
  const QuantizedReliability r = QuantizedReliability::from({0.9f, 0.1f});
  map.assimilate({2, 3}, 1.0f, r);
  map.assimilate({5, 1}, -0.5f, r);
  EXPECT_EQ(map.changedBox(), CellBox::of({2, 1}, {5, 3}));
  const MapPatch patch = map.takeChanges();
  ASSERT_TRUE(patch.consistent());
  EXPECT_EQ(patch.box, CellBox::of({2, 1}, {5, 3}));
  EXPECT_FLOAT_EQ(patch.at({2, 3}), map.messageLogRatio({2, 3}));
  EXPECT_FLOAT_EQ(patch.at({5, 1}), map.messageLogRatio({5, 1}));
  EXPECT_GT(patch.at({2, 3}), 0.0f);
  EXPECT_LT(patch.at({5, 1}), 0.0f);
  EXPECT_TRUE(std::isnan(patch.at({3, 2})));  // never observed: no message
  EXPECT_TRUE(map.changedBox().empty());
  EXPECT_TRUE(map.takeChanges().empty());
  EXPECT_EQ(map.observedBox(), CellBox::of({2, 1}, {5, 3}));
}

TEST(LocalMap, GrowthKeepsTheAccumulatedEvidence) {
  const GridGeometry g(0.1);
  LocalMapParams p;
  p.growth_chunk_cells = 4;
  LocalMap map(g, p);
  const QuantizedReliability r = QuantizedReliability::from({0.8f, 0.2f});
  map.assimilate({0, 0}, 0.7f, r);
  map.assimilate({1, 2}, -0.3f, r);
  const CellBox before = map.bounds();
  map.assimilate({-50, 90}, 0.2f, r);
  map.assimilate({70, -33}, 0.2f, r);
  EXPECT_NE(map.bounds(), before);
  EXPECT_FLOAT_EQ(map.evidence({0, 0}), 0.7f);
  EXPECT_FLOAT_EQ(map.evidence({1, 2}), -0.3f);
  EXPECT_EQ(map.reliability({1, 2}).hit, r.value().hit);
  EXPECT_FALSE(map.observed({1, 1}));
}

TEST(LocalMap, SensorForgettingFollowsTheForgettingMatrixForTheElapsedTime) {
  const GridGeometry g(0.1);
  // Thesis 4.26: tau0 5.85 s at 0.3 s gives s = 0.95.
  LocalMap map(g, withForgetting(5.85, 0.3));
  LocalMap twice(g, withForgetting(5.85, 0.3));
  const QuantizedReliability r = QuantizedReliability::from({0.9f, 0.1f});
  for (LocalMap* m : {&map, &twice}) {
    m->assimilate({0, 0}, 2.0f, r);
    m->assimilate({1, 0}, -1.0f, r);
  }
  map.forget(0.6);
  twice.forget(0.3);
  twice.forget(0.3);
  const ForgettingMatrix step = ForgettingMatrix::fromTimeConstant(5.85, 0.3);
  const float expected = forgetEvidence(forgetEvidence(2.0f, step), step);
  EXPECT_NEAR(map.evidence({0, 0}), expected, 1e-5);
  EXPECT_NEAR(twice.evidence({0, 0}), expected, 1e-5);
  EXPECT_NEAR(map.evidence({1, 0}), forgetEvidence(forgetEvidence(-1.0f, step), step), 1e-5);
  EXPECT_FALSE(map.observed({0, 1}));  // forgetting does not invent observations
  // Long enough: back to total ignorance.
  map.forget(600.0);
  EXPECT_NEAR(map.evidence({0, 0}), 0.0f, 1e-4);
  EXPECT_NEAR(map.messageLogRatio({0, 0}), 0.0f, 1e-4);
  // Disabled: nothing changes.
  LocalMap still(g, LocalMapParams{});
  still.assimilate({0, 0}, 2.0f, r);
  still.takeChanges();
  still.forget(100.0);
  EXPECT_FLOAT_EQ(still.evidence({0, 0}), 2.0f);
  EXPECT_TRUE(still.changedBox().empty());
}

TEST(LocalMap, AssimilatesASonarReading) {
  const GridGeometry g(0.1);
  LocalMap map(g, LocalMapParams{});
  SonarEvidence evidence(RangeEvidenceParams{},
                         ReliabilityLookup::fromModel(SonarModel(), 5.1, 0.3));
  RangeReading reading;
  reading.range = 1.5;
  reading.pose = {0.05, 0.05, 0.0};
  EXPECT_EQ(map.assimilate(evidence, reading), ReadingStatus::kAccepted);
  const CellIndex arc = g.cellOf(1.55, 0.05), free = g.cellOf(0.85, 0.05);
  EXPECT_GT(map.evidence(arc), 0.0f);
  EXPECT_LT(map.evidence(free), 0.0f);
  EXPECT_FALSE(map.observed(g.cellOf(2.5, 0.05)));
  // The stored CPT is the sonar model's at that distance.
  const Reliability expected = SonarModel().reliability(1.5, 0.0);
  EXPECT_NEAR(map.reliability(arc).hit, expected.hit, 0.01);
  reading.range = NAN;
  EXPECT_EQ(map.assimilate(evidence, reading), ReadingStatus::kRejectedNaN);
  EXPECT_EQ(evidence.counters().rejected(), 1u);
}

TEST(LocalMap, RejectsBadParameters) {
  LocalMapParams p;
  p.evidence_bound = 0.0f;
  EXPECT_THROW(LocalMap(GridGeometry(0.1), p), std::invalid_argument);
  p = LocalMapParams{};
  p.growth_chunk_cells = 0;
  EXPECT_THROW(LocalMap(GridGeometry(0.1), p), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
