// The behaviours of thesis chapter 4 (digest section 12, claims 2, 6-25, 30) on the cell network
// with the default sonar and vision models (config/environment_models.yaml). Claims 1 and 5 are in
// forgetting_test / polytree_test, 3-4 in elfes_grid_test, 26 in sensor_model_test, 29 in
// polytree_test.
#include "fusion_core/environment/cell_belief.h"
#include "fusion_core/environment/cell_network.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fusion_core::environment {
namespace {

const std::vector<double> kRanges = {0.3, 0.5, 1, 1.5, 2, 3, 4, 5, 7, 10};  // m, Cases I-III
const Likelihood kPositive{0.7, 0.2};
const Likelihood kNegative{0.2, 0.7};
constexpr double kNoBound = std::numeric_limits<double>::infinity();
const ForgettingMatrix kThesisForgetting = ForgettingMatrix::fromTimeConstant(5.85, 0.3);

struct Models {
  SonarModel sonar;
  VisionModel vision;
};

// Posterior after one reading of each listed sensor (nullptr model = sensor silent).
double posterior(double range, const SensorModel* sonar, Likelihood sonar_reading,
                 const SensorModel* vision, Likelihood vision_reading, double prior = 0.5) {
  CellNetwork net(prior);
  if (sonar) net.observe(net.addSensor("sonar"), sonar_reading, sonar->reliability(range, 0.0));
  if (vision) net.observe(net.addSensor("vision"), vision_reading, vision->reliability(range, 0.0));
  return net.belief();
}

// Claim 7 (Case I): each sensor alone is above 0.5, decreasing toward 0.5 with range; sonar-only
// above vision-only at short range, below beyond ~5 m. One sensor is enough to work.
TEST(ThesisClaims, CaseISingleSensor) {
  const Models m;
  double previous_sonar = 1.0, previous_vision = 1.0;
  for (double r : kRanges) {
    const double sonar = posterior(r, &m.sonar, kPositive, nullptr, {});
    const double vision = posterior(r, nullptr, {}, &m.vision, kPositive);
    EXPECT_GT(sonar, 0.5) << r;
    EXPECT_GT(vision, 0.5) << r;
    EXPECT_LT(sonar, previous_sonar) << r;
    EXPECT_LT(vision, previous_vision) << r;
    previous_sonar = sonar;
    previous_vision = vision;
    if (r <= 4) {
      EXPECT_GT(sonar, vision) << r;
    }
    if (r >= 7) {
      EXPECT_LT(sonar, vision) << r;
    }
  }
  EXPECT_LT(previous_sonar - 0.5, 0.05);  // at 10 m both are near 0.5
}

// Claims 8, 9 (Case II): agreement reinforces; both negative is below each single one and rises
// toward 0.5 with distance.
TEST(ThesisClaims, CaseIIAgreement) {
  const Models m;
  double previous_negative = 0.0;
  for (double r : kRanges) {
    const double fused = posterior(r, &m.sonar, kPositive, &m.vision, kPositive);
    EXPECT_GT(fused, posterior(r, &m.sonar, kPositive, nullptr, {})) << r;
    EXPECT_GT(fused, posterior(r, nullptr, {}, &m.vision, kPositive)) << r;
    const double sonar_neg = posterior(r, &m.sonar, kNegative, nullptr, {});
    const double vision_neg = posterior(r, nullptr, {}, &m.vision, kNegative);
    const double fused_neg = posterior(r, &m.sonar, kNegative, &m.vision, kNegative);
    EXPECT_LT(sonar_neg, 0.5) << r;  // claim 11: a single negative reading
    EXPECT_LT(vision_neg, 0.5) << r;
    EXPECT_LT(fused_neg, sonar_neg) << r;
    EXPECT_LT(fused_neg, vision_neg) << r;
    EXPECT_GT(fused_neg, previous_negative) << r;
    previous_negative = fused_neg;
  }
}

// Claim 10 (Case III): contradiction gives a posterior strictly between the single-sensor ones,
// closer to the sensor that is more reliable at that distance.
TEST(ThesisClaims, CaseIIIContradiction) {
  const Models m;
  for (double r : kRanges) {
    const double sonar = posterior(r, &m.sonar, kPositive, nullptr, {});
    const double vision = posterior(r, nullptr, {}, &m.vision, kNegative);
    const double fused = posterior(r, &m.sonar, kPositive, &m.vision, kNegative);
    EXPECT_LT(fused, sonar) << r;
    EXPECT_GT(fused, vision) << r;
    if (r <= 4) {
      EXPECT_LT(sonar - fused, fused - vision) << r;
      EXPECT_GT(fused, 0.5) << r;
    }
    if (r >= 7) {
      EXPECT_GT(sonar - fused, fused - vision) << r;
      EXPECT_LT(fused, 0.5) << r;
    }
  }
}

// Claim 12 (Case IV static): 50 readings at 1 m: monotone rise to a limit below 1 set by the CPT
// and the prior; the agreeing fused curve is above both single curves.
TEST(ThesisClaims, CaseIVStaticSaturatesBelowOne) {
  const Models m;
  const Reliability rs = m.sonar.reliability(1.0, 0.0), rv = m.vision.reliability(1.0, 0.0);
  for (double bound : {static_cast<double>(kDefaultEvidenceBound), kNoBound}) {
    CellNetwork sonar(0.5, bound), vision(0.5, bound), both(0.5, bound);
    const int s = sonar.addSensor("sonar"), v = vision.addSensor("vision");
    const int bs = both.addSensor("sonar"), bv = both.addSensor("vision");
    double previous = 0.5;
    for (int t = 0; t < 50; ++t) {
      sonar.observe(s, kPositive, rs);
      vision.observe(v, kPositive, rv);
      both.observe(bs, kPositive, rs);
      both.observe(bv, kPositive, rv);
      EXPECT_GE(sonar.belief(), previous);
      previous = sonar.belief();
      EXPECT_GT(both.belief(), sonar.belief());
      EXPECT_GT(both.belief(), vision.belief());
    }
    EXPECT_LT(both.belief(), 1.0);
    // The limit: the message of the saturated Lambda through the current CPT.
    const CellMessage limit = messageFromLogRatio(bound, rs);
    EXPECT_NEAR(sonar.belief(), limit.occupied / (limit.occupied + limit.free), 1e-9);
    if (std::isinf(bound)) {  // Lambda -> (1, 0): pi hit / (pi hit + (1-pi) false_alarm)
      EXPECT_NEAR(sonar.belief(), double(rs.hit) / (double(rs.hit) + rs.false_alarm), 1e-9);
    }
  }
}

// Claim 13: contradictory readings over time: fused stays between; vision-only with (0.2, 0.7)
// keeps decreasing.
TEST(ThesisClaims, CaseIVContradictoryOverTime) {
  const Models m;
  const Reliability rs = m.sonar.reliability(1.0, 0.0), rv = m.vision.reliability(1.0, 0.0);
  CellNetwork sonar(0.5), vision(0.5), both(0.5);
  const int s = sonar.addSensor("sonar"), v = vision.addSensor("vision");
  const int bs = both.addSensor("sonar"), bv = both.addSensor("vision");
  double previous_vision = 0.5;
  for (int t = 0; t < 50; ++t) {
    sonar.observe(s, kPositive, rs);
    vision.observe(v, kNegative, rv);
    both.observe(bs, kPositive, rs);
    both.observe(bv, kNegative, rv);
    EXPECT_LT(both.belief(), sonar.belief());
    EXPECT_GT(both.belief(), vision.belief());
    EXPECT_LE(vision.belief(), previous_vision);
    if (t < 2) {
      EXPECT_LT(vision.belief(), previous_vision);
    }
    previous_vision = vision.belief();
  }
}

// Claim 14: approach from 8 m to 2 m at 0.3 m/s (a reading every 0.3 s): the belief rises as the
// robot approaches, is highest at the closest point, and ends below the 1 m static saturation.
TEST(ThesisClaims, CaseIVApproach) {
  const Models m;
  CellNetwork sonar(0.5), vision(0.5), both(0.5), static_1m(0.5);
  const int s = sonar.addSensor("sonar"), v = vision.addSensor("vision");
  const int bs = both.addSensor("sonar"), bv = both.addSensor("vision");
  const int s1 = static_1m.addSensor("sonar"), v1 = static_1m.addSensor("vision");
  for (int t = 0; t < 50; ++t) {
    static_1m.observe(s1, kPositive, m.sonar.reliability(1.0, 0.0));
    static_1m.observe(v1, kPositive, m.vision.reliability(1.0, 0.0));
  }
  std::vector<double> curve[3];
  for (double d = 8.0; d >= 2.0 - 1e-9; d -= 0.3 * 0.3) {
    const Reliability rs = m.sonar.reliability(d, 0.0), rv = m.vision.reliability(d, 0.0);
    sonar.observe(s, kPositive, rs);
    vision.observe(v, kPositive, rv);
    both.observe(bs, kPositive, rs);
    both.observe(bv, kPositive, rv);
    curve[0].push_back(sonar.belief());
    curve[1].push_back(vision.belief());
    curve[2].push_back(both.belief());
  }
  EXPECT_GE(curve[0].size(), 60u);
  for (const auto& c : curve) {
    for (std::size_t k = 1; k < c.size(); ++k) EXPECT_GT(c[k], c[k - 1]) << k;
  }
  EXPECT_LT(curve[2].back(), static_1m.belief());
  EXPECT_GT(curve[2].back(), curve[0].back());
  EXPECT_GT(curve[2].back(), curve[1].back());
}

// Claim 15: a prior of 0.8 with no evidence decays to 0.5 under M_x = 0.95/0.05: 0.77 after one
// step, ~0.605 after 10, ~0.537 after 20, < 0.503 after 44. A prior of 0.5 is unaffected.
TEST(ThesisClaims, PriorForgettingWithoutEvidence) {
  CellNetwork net(0.8);
  net.addSensor("sonar");  // present, never reports
  std::vector<double> b = {net.belief()};
  for (int k = 0; k < 50; ++k) {
    net.forgetPrior(kThesisForgetting);
    b.push_back(net.belief());
  }
  EXPECT_NEAR(b[1], 0.77, 5e-4);
  EXPECT_NEAR(b[10], 0.605, 1e-3);
  EXPECT_NEAR(b[20], 0.537, 1e-3);
  EXPECT_LT(b[44], 0.503);
  for (std::size_t k = 1; k < b.size(); ++k) EXPECT_LT(b[k], b[k - 1]);
  CellNetwork half(0.5);
  half.forgetPrior(kThesisForgetting);
  EXPECT_DOUBLE_EQ(half.belief(), 0.5);
}

// Claim 16: prior 0.8, sonar (0.7, 0.3) at 1 m repeated: the belief rises to ~0.97 and stays; once
// prior forgetting starts it falls to a floor > 0.5, the sensor-only saturation value (prior 0.5).
TEST(ThesisClaims, PriorForgettingWithSustainedEvidenceFallsToAFloor) {
  const SonarModel sonar;
  const Reliability r = sonar.reliability(1.0, 0.0);
  for (double bound : {static_cast<double>(kDefaultEvidenceBound), kNoBound}) {
    CellNetwork net(0.8, bound);
    const int s = net.addSensor("sonar");
    for (int t = 0; t < 60; ++t) net.observe(s, {0.7, 0.3}, r);
    const double saturated = net.belief();
    if (std::isinf(bound)) {
      EXPECT_NEAR(saturated, 0.97, 0.01);  // the thesis's 0.97 (Fig 4-26) with this sonar model
      EXPECT_GT(net.accumulated(s), 1.0 - 1e-12);  // the sensor's Lambda tends to (1, 0)
    }
    CellNetwork floor_net(0.5, bound);
    const int fs = floor_net.addSensor("sonar");
    for (int t = 0; t < 60; ++t) floor_net.observe(fs, {0.7, 0.3}, r);
    const double floor = floor_net.belief();
    double previous = saturated;
    for (int t = 0; t < 300; ++t) {
      net.forgetPrior(kThesisForgetting);
      net.observe(s, {0.7, 0.3}, r);
      EXPECT_LE(net.belief(), previous + 1e-15);
      EXPECT_GE(net.belief(), floor - 1e-12);
      previous = net.belief();
    }
    EXPECT_NEAR(net.belief(), floor, 1e-9);
    EXPECT_GT(floor, 0.5);
    EXPECT_LT(floor, saturated);
  }
}

// Claim 17: forgetting speed scales with tau0; with a saturated sensor and the prior forgotten at a
// longer period than the readings, the belief shows steps at each prior decrement.
TEST(ThesisClaims, ForgettingSpeedAndSteps) {
  const Reliability r = SonarModel().reliability(1.0, 0.0);
  CellNetwork fast(0.8), slow(0.8);
  const int fs = fast.addSensor("sonar"), ss = slow.addSensor("sonar");
  const ForgettingMatrix m_fast = ForgettingMatrix::fromTimeConstant(5.85, 0.3);
  const ForgettingMatrix m_slow = ForgettingMatrix::fromTimeConstant(11.7, 0.3);
  for (int t = 0; t < 30; ++t) {
    fast.observe(fs, {0.7, 0.3}, r);
    slow.observe(ss, {0.7, 0.3}, r);
  }
  double previous = fast.belief();
  for (int t = 1; t <= 100; ++t) {
    const bool decrement = t % 10 == 0;  // prior forgotten every 10th reading
    if (decrement) {
      fast.forgetPrior(m_fast);
      slow.forgetPrior(m_slow);
    }
    fast.observe(fs, {0.7, 0.3}, r);
    slow.observe(ss, {0.7, 0.3}, r);
    if (decrement) {
      EXPECT_LT(fast.belief(), previous);  // a step down
      EXPECT_LT(fast.belief(), slow.belief());
    } else {
      EXPECT_DOUBLE_EQ(fast.belief(), previous);  // flat between steps
    }
    previous = fast.belief();
  }
}

// Number of readings of `reversal` after a long phase of `history` until the belief crosses back
// below 0.5 ("reaction time", our definition: the first reading after which belief < 0.5).
int reactionTime(Likelihood history, Likelihood reversal) {
  const Reliability r = SonarModel().reliability(1.0, 0.0);
  CellNetwork net(0.5);
  const int s = net.addSensor("sonar");
  for (int t = 0; t < 200; ++t) net.observe(s, history, r);
  for (int n = 1; n <= 1000; ++n) {
    net.observe(s, reversal, r);
    if (net.belief() < 0.5) return n;
  }
  return -1;
}

// Claims 18-20: after a long (0.6, 0.5) input, (0.5, 0.6) shows after ~15 readings and (0.2, 0.9)
// after ~2; the more certain the change, the faster the reaction.
TEST(ThesisClaims, ReactionToAChangeAfterALongConstantInput) {
  const int weak = reactionTime({0.6, 0.5}, {0.5, 0.6});
  const int strong = reactionTime({0.6, 0.5}, {0.2, 0.9});
  EXPECT_GE(weak, 12);
  EXPECT_LE(weak, 18);
  EXPECT_GE(strong, 1);
  EXPECT_LE(strong, 3);
  int previous = weak;
  for (Likelihood change : {Likelihood{0.45, 0.65}, Likelihood{0.4, 0.7}, Likelihood{0.3, 0.8},
                            Likelihood{0.2, 0.9}, Likelihood{0.1, 0.95}}) {
    const int n = reactionTime({0.6, 0.5}, change);
    EXPECT_LE(n, previous);
    previous = n;
  }
  EXPECT_LT(previous, weak);
}

// Claims 21-23: sensor forgetting. Readings continuing keep the belief high (small decrease);
// readings stopping return the belief to the prior 0.8, and the sensor's Lambda to (0.5, 0.5).
TEST(ThesisClaims, SensorForgetting) {
  const Reliability r = SonarModel().reliability(1.0, 0.0);
  CellNetwork observing(0.8), silent(0.8);
  const int so = observing.addSensor("sonar"), ss = silent.addSensor("sonar");
  for (int t = 0; t < 30; ++t) {
    observing.observe(so, {0.9, 0.3}, r);
    silent.observe(ss, {0.9, 0.3}, r);
  }
  const double before = observing.belief();
  EXPECT_GT(before, 0.9);
  double lowest = before;
  for (int t = 0; t < 100; ++t) {
    observing.forgetSensor(so, kThesisForgetting);
    lowest = std::min(lowest, observing.belief());
    observing.observe(so, {0.9, 0.3}, r);
    lowest = std::min(lowest, observing.belief());
  }
  EXPECT_LT(lowest, before);         // a decrease ...
  EXPECT_GT(lowest, before - 0.05);  // ... a small one
  EXPECT_NEAR(observing.belief(), before, 0.05);
  double previous = silent.belief();
  for (int t = 0; t < 300; ++t) {
    silent.forgetSensor(ss, kThesisForgetting);
    EXPECT_LT(silent.belief(), previous + 1e-15);
    previous = silent.belief();
  }
  EXPECT_NEAR(silent.belief(), 0.8, 1e-9);  // the prior, not 0.5
  EXPECT_NEAR(silent.accumulated(ss), 0.5, 1e-9);
}

// Claim 24: a saturated sensor (Lambda = (1, 0)) does not make the cell certain; the belief stays
// constant under more of the same, and moves with an opposite sensor or a prior change.
TEST(ThesisClaims, SaturatedSensorIsNotACertainCell) {
  const Reliability r = SonarModel().reliability(1.0, 0.0);
  float l = INFINITY;  // the compact store of a saturated sensor (Elfes mode, no bound)
  CellMessage m = message(l, r);
  const double b = belief(0.5, &m, 1);
  EXPECT_LT(b, 1.0);
  EXPECT_NEAR(b, r.hit / (r.hit + r.false_alarm), 1e-7);
  l = accumulate(l, {0.7, 0.2}, INFINITY);
  m = message(l, r);
  EXPECT_EQ(belief(0.5, &m, 1), b);
  EXPECT_LT(belief(0.3, &m, 1), b);
  const CellMessage two[2] = {m, message(accumulate(0.0f, kNegative), r)};
  EXPECT_LT(belief(0.5, two, 2), b);
}

// Claim 25: as the range grows the CPT rows tend to (0.5, 0.5) and any reading leaves the prior.
TEST(ThesisClaims, FarCellsKeepThePrior) {
  const Models m;
  for (double prior : {0.2, 0.5, 0.8}) {
    for (const SensorModel* model :
         {static_cast<const SensorModel*>(&m.sonar), static_cast<const SensorModel*>(&m.vision)}) {
      EXPECT_NEAR(posterior(1e4, model, {0.9, 0.1}, nullptr, {}, prior), prior, 1e-4);
    }
    CellNetwork net(prior);
    const int s = net.addSensor("sonar");
    for (int t = 0; t < 20; ++t) net.observe(s, {0.9, 0.1}, kUninformative);
    EXPECT_NEAR(net.belief(), prior, 1e-15);
  }
}

// Claim 2: M_x = I gives exactly the static network.
TEST(ThesisClaims, IdentityForgettingIsTheStaticNetwork) {
  const Reliability r = SonarModel().reliability(1.5, 0.1);
  CellNetwork with(0.7), without(0.7);
  const int sw = with.addSensor("sonar"), so = without.addSensor("sonar");
  for (int t = 0; t < 40; ++t) {
    const Likelihood reading = t % 3 ? kPositive : kNegative;
    with.forgetPrior(ForgettingMatrix::identity());
    with.forgetSensor(sw, ForgettingMatrix::fromTimeConstant(INFINITY, 0.3));
    with.observe(sw, reading, r);
    without.observe(so, reading, r);
    EXPECT_EQ(with.belief(), without.belief());
  }
}

// Claim 6: evidence accumulates multiplicatively; only each reading's ratio matters.
TEST(ThesisClaims, OnlyTheLikelihoodRatioMatters) {
  const Reliability r = VisionModel().reliability(2.0, 0.0);
  CellNetwork a(0.4, INFINITY), b(0.4, INFINITY);
  const int sa = a.addSensor("vision"), sb = b.addSensor("vision");
  for (int t = 0; t < 20; ++t) {
    const Likelihood reading = t % 4 ? Likelihood{0.7, 0.2} : Likelihood{0.3, 0.6};
    a.observe(sa, reading, r);
    b.observe(sb, {reading.occupied * 7.3, reading.free * 7.3}, r);
    EXPECT_NEAR(a.belief(), b.belief(), 1e-12);
  }
}

// Claim 30: a failed sensor sends nothing and the rest keeps working; meanwhile the fusion node
// keeps sending it pi messages, and when it returns it resumes from its own accumulated evidence.
TEST(ThesisClaims, SensorFailureAndRecovery) {
  const Models m;
  const Reliability rs = m.sonar.reliability(2.0, 0.0), rv = m.vision.reliability(2.0, 0.0);
  CellNetwork net(0.5);
  const int s = net.addSensor("sonar"), v = net.addSensor("vision");
  for (int t = 0; t < 3; ++t) {
    net.observe(s, kPositive, rs);
    net.observe(v, kPositive, rv);
  }
  const double vision_evidence = net.accumulated(v);
  double previous_pi = net.piMessage(v)[0];
  for (int t = 0; t < 5; ++t) {  // vision is down
    const double before = net.belief();
    net.observe(s, kNegative, rs);
    EXPECT_LT(net.belief(), before);              // sonar alone still moves the cell
    EXPECT_LT(net.piMessage(v)[0], previous_pi);  // vision is told about it
    previous_pi = net.piMessage(v)[0];
  }
  EXPECT_EQ(net.accumulated(v), vision_evidence);
  net.observe(v, kPositive, rv);  // back
  // Same as a network that saw the same readings without an outage.
  CellNetwork reference(0.5);
  const int rs_id = reference.addSensor("sonar"), rv_id = reference.addSensor("vision");
  for (int t = 0; t < 3; ++t) reference.observe(rs_id, kPositive, rs);
  for (int t = 0; t < 5; ++t) reference.observe(rs_id, kNegative, rs);
  for (int t = 0; t < 4; ++t) reference.observe(rv_id, kPositive, rv);
  EXPECT_NEAR(net.belief(), reference.belief(), 1e-12);
}

}  // namespace
}  // namespace fusion_core::environment
