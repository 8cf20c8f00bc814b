#include "fusion_core/environment/local_map.h"

#include "fusion_core/environment/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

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

TEST(LocalMap, ChangesSurviveGrowthInEveryDirection) {
  const GridGeometry g(0.1);
  LocalMapParams p;
  p.growth_chunk_cells = 4;
  LocalMap map(g, p);
  const QuantizedReliability r = QuantizedReliability::from({0.9f, 0.1f});
  map.assimilate({1, 1}, 1.0f, r);
  map.assimilate({-30, -41}, -1.0f, r);  // grows down and left: rows re-indexed
  map.assimilate({25, 60}, 0.5f, r);     // grows up and right
  const MapPatch patch = map.takeChanges();
  ASSERT_TRUE(patch.consistent());
  EXPECT_EQ(patch.box, CellBox::of({-30, -41}, {25, 60}));
  int messages = 0;
  for (float m : patch.message_log_ratio) messages += !std::isnan(m);
  EXPECT_EQ(messages, 3);
  EXPECT_FLOAT_EQ(patch.at({1, 1}), map.messageLogRatio({1, 1}));
  EXPECT_FLOAT_EQ(patch.at({-30, -41}), map.messageLogRatio({-30, -41}));
  EXPECT_FLOAT_EQ(patch.at({25, 60}), map.messageLogRatio({25, 60}));
  // A later change reports only itself.
  map.assimilate({1, 1}, 1.0f, r);
  const MapPatch next = map.takeChanges();
  EXPECT_EQ(next.box, CellBox::of({1, 1}, {1, 1}));
}

TEST(LocalMap, UnboundedElfesEvidenceStaysFinite) {
  const GridGeometry g(0.1);
  LocalMapParams p;
  p.evidence_bound = INFINITY;  // Elfes mode
  LocalMap map(g, p);
  for (int i = 0; i < 100; ++i) {
    map.assimilate({0, 0}, Likelihood{0.9, 0.1}, Reliability{1.0f, 0.0f});
  }
  EXPECT_FLOAT_EQ(map.evidence({0, 0}), LocalMap::kMaxEvidence);
  // Identity CPT: the message is the evidence itself.
  EXPECT_NEAR(map.messageLogRatio({0, 0}), LocalMap::kMaxEvidence, 1e-3);
  map.assimilate({1, 0}, Likelihood{0.9, 0.1}, Reliability{1.0f, 0.0f});
  EXPECT_NEAR(map.messageLogRatio({1, 0}), std::log(9.0), 1e-5);
}

TEST(LocalMap, AssimilatesAVisionScanOncePerCell) {
  const GridGeometry g(0.1);
  LocalMap map(g, LocalMapParams{});
  VisionScanEvidence evidence(RangeEvidenceParams{},
                              ReliabilityLookup::fromModel(VisionModel(), 10.1, 0.4));
  std::vector<float> ranges(320, 3.0f);
  RangeScan scan;
  scan.pose = {0.05, 0.05, 0.0};
  scan.angle_increment = (45.0 * M_PI / 180.0) / ranges.size();
  scan.angle_min = -22.5 * M_PI / 180.0 + 0.5 * scan.angle_increment;
  scan.ranges = ranges.data();
  scan.count = ranges.size();
  const ScanOutcome outcome = map.assimilate(evidence, scan);
  EXPECT_EQ(outcome.beams_used, 320u);
  // 320 beams, yet a free cell near the camera got exactly one free reading.
  EXPECT_NEAR(map.evidence(g.cellOf(0.55, 0.05)), std::log(0.2 / 0.7), 1e-6);
  EXPECT_NEAR(map.evidence(g.cellOf(3.05, 0.05)), std::log(0.7 / 0.2), 1e-6);
  EXPECT_FALSE(map.observed(g.cellOf(3.55, 0.05)));
}

TEST(LocalMap, ReadingsFromAbsurdPosesAreRejectedNotStored) {
  const GridGeometry g(0.1);
  LocalMapParams p;
  p.max_extent_cells = 1000;  // +-100 m
  LocalMap map(g, p);
  SonarEvidence evidence(RangeEvidenceParams{}, ReliabilityLookup());
  RangeReading reading;
  reading.range = 2.0;
  reading.pose = {1.0e7, 0.0, 0.0};  // a bad transform
  map.assimilate(evidence, reading);
  EXPECT_EQ(map.rejectedOutsideMap(), 1u);
  EXPECT_TRUE(map.bounds().empty());
  EXPECT_TRUE(map.changedBox().empty());
  reading.pose = {99.0, 0.0, 0.0};  // its cone reaches past 100 m
  map.assimilate(evidence, reading);
  EXPECT_EQ(map.rejectedOutsideMap(), 2u);
  reading.pose = {0.0, 0.0, 0.0};
  map.assimilate(evidence, reading);
  EXPECT_EQ(map.rejectedOutsideMap(), 2u);
  EXPECT_FALSE(map.changedBox().empty());
  map.assimilate({5000, 0}, 1.0f, QuantizedReliability{});
  EXPECT_EQ(map.rejectedOutsideMap(), 3u);
  EXPECT_FALSE(map.observed({5000, 0}));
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
