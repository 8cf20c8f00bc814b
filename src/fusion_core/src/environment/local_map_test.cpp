#include "fusion_core/environment/local_map.h"

#include "fusion_core/environment/cell_network.h"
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
  Reliability reference_cpt = kUninformative;
  int kept = 0;
  for (int k = 0; k < 200; ++k) {
    const Likelihood reading{lambda(rng), lambda(rng)};
    float a = prob(rng), b = prob(rng);
    // Quantised as the map stores it, so the CPT rule decides on the same numbers.
    const Reliability reliability =
        QuantizedReliability::from({std::max(a, b), std::min(a, b)}).value();
    ASSERT_TRUE(map.assimilate(cell, reading, reliability));
    const float before = reference;
    reference = accumulate(reference, reading);
    ASSERT_FLOAT_EQ(map.evidence(cell), reference);
    // The stored CPT follows cell_belief.h's rule (keepsReadingDirection).
    reference_cpt =
        k == 0 ? reliability
               : reliabilityAfterReading(before, reference, reading, reference_cpt, reliability);
    kept += reference_cpt.hit != reliability.hit;
    // The message is cell_belief.h's message() with the stored (2-byte) reliability.
    const Reliability stored = map.reliability(cell);
    EXPECT_NEAR(stored.hit, reference_cpt.hit, 1e-6f) << k;
    EXPECT_NEAR(stored.false_alarm, reference_cpt.false_alarm, 1e-6f) << k;
    const CellMessage m = message(reference, stored);
    EXPECT_NEAR(map.messageLogRatio(cell), std::log(m.occupied / m.free), 2e-5);
  }
  EXPECT_GT(kept, 10);  // the sequence exercises both branches of the rule
  EXPECT_LT(kept, 190);
  EXPECT_FALSE(map.assimilate(cell, Likelihood{NAN, 0.2}, Reliability{}));
  EXPECT_FALSE(map.assimilate(cell, Likelihood{0.7, 0.0}, Reliability{}));
  EXPECT_FLOAT_EQ(map.evidence(cell), reference);
}

// P(occupied) of a cell whose only information is this map's message (prior 0.5).
double beliefOf(const LocalMap& map, CellIndex cell) {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(map.messageLogRatio(cell))));
}

// Issue 12: a wall cell saturated from 1 m is not lowered by a confirming reading from 4 m (with
// eq. 4.14's "current CPT" it fell from 0.84 to 0.64); disconfirming readings still lower it.
TEST(LocalMap, AConfirmingReadingFromFarDoesNotLowerACellSaturatedFromNear) {
  const SonarModel sonar;
  const Reliability near = sonar.reliability(1.0, 0.0), far = sonar.reliability(4.0, 0.0);
  const Likelihood confirming{0.7, 0.2}, disconfirming{0.2, 0.7};
  LocalMap map(GridGeometry(0.1), LocalMapParams{});
  const CellIndex wall{10, 0};
  for (int t = 0; t < 50; ++t) ASSERT_TRUE(map.assimilate(wall, confirming, near));
  const double saturated = beliefOf(map, wall);
  EXPECT_NEAR(saturated, 0.844, 0.005);
  // What eq. 4.14 would give: the saturated Lambda through the 4 m CPT.
  const CellMessage thesis = messageFromLogRatio(kDefaultEvidenceBound, far);
  EXPECT_NEAR(thesis.occupied / (thesis.occupied + thesis.free), 0.64, 0.01);
  ASSERT_TRUE(map.assimilate(wall, confirming, far));
  EXPECT_GE(beliefOf(map, wall), saturated - 1e-6);
  EXPECT_NEAR(map.reliability(wall).hit, near.hit, 0.5f / 255.0f);  // the 1 m CPT stays
  // Disconfirming readings lower it, from either range.
  ASSERT_TRUE(map.assimilate(wall, disconfirming, far));
  const double once = beliefOf(map, wall);
  EXPECT_LT(once, saturated - 0.01);
  ASSERT_TRUE(map.assimilate(wall, disconfirming, near));
  EXPECT_LT(beliefOf(map, wall), once - 0.01);
}

// Property over random sequences (ranges 0.3-5 m, off-axis up to 12.5 deg, random confirming
// likelihoods): the belief never decreases under confirming evidence, then never increases under
// disconfirming evidence and falls below 0.5. Local map (float) and cell network (double) alike.
TEST(LocalMap, ConfirmingEvidenceNeverLowersTheBelief) {
  const SonarModel sonar;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> range(0.3, 5.0), angle(-0.22, 0.22), weak(0.2, 0.95),
      ratio(1.01, 8.0);
  constexpr double kFloat = 1e-6;  // float rounding of the stored log ratios
  for (int trial = 0; trial < 200; ++trial) {
    LocalMap map(GridGeometry(0.1), LocalMapParams{});
    CellNetwork net(0.5);
    const int s = net.addSensor("sonar");
    const CellIndex cell{1, 2};
    double map_previous = 0.5, net_previous = 0.5;
    for (int step = 0; step < 60; ++step) {
      const bool confirming = step < 40;
      const double a = weak(rng), b = a / ratio(rng);  // a > b
      const Likelihood reading = confirming ? Likelihood{a, b} : Likelihood{b, a};
      const Reliability r = sonar.reliability(range(rng), angle(rng));
      ASSERT_TRUE(map.assimilate(cell, reading, r));
      ASSERT_TRUE(net.observe(s, reading, r));
      const double map_now = beliefOf(map, cell), net_now = net.belief();
      if (confirming) {
        ASSERT_GE(map_now, map_previous - kFloat) << "trial " << trial << " step " << step;
        ASSERT_GE(net_now, net_previous - 1e-12) << "trial " << trial << " step " << step;
      } else {
        ASSERT_LE(map_now, map_previous + kFloat) << "trial " << trial << " step " << step;
        ASSERT_LE(net_now, net_previous + 1e-12) << "trial " << trial << " step " << step;
        if (step == 40) {
          ASSERT_LT(map_now, map_previous) << trial;
          ASSERT_LT(net_now, net_previous) << trial;
        }
      }
      map_previous = map_now;
      net_previous = net_now;
    }
    EXPECT_LT(map_previous, 0.5) << trial;
    EXPECT_LT(net_previous, 0.5) << trial;
  }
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
