#include "fusion_core/environment/sensor_agreement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {
namespace {

// A patch over a row of `width` cells at y, every cell carrying `log_ratio`.
MapPatch row(std::int32_t y, std::int32_t width, float log_ratio) {
  MapPatch p;
  p.box = CellBox::of({0, y}, {width - 1, y});
  p.message_log_ratio.assign(static_cast<std::size_t>(width), log_ratio);
  return p;
}

struct Network {
  GlobalMap map{GridGeometry(0.1), GlobalMapParams{}};
  SensorAgreement agreement;
  Network() {
    map.addSensor("belt");
    map.addSensor("turrets");
    map.addSensor("vision");
  }
  const SensorJudgement& send(const std::string& sensor, const MapPatch& patch, double t) {
    const SensorJudgement& j = agreement.assess(sensor, patch, map, t);
    EXPECT_TRUE(map.applyPatch(sensor, patch));
    return j;
  }
};

TEST(SensorAgreement, ASensorAloneIsNotJudged) {
  Network net;
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(net.send("belt", row(0, 50, 1.5f), 0.5 * k).verdict, SensorVerdict::kUnjudged);
  }
  EXPECT_EQ(net.agreement.judgements(10.0).at(0).compared_total, 0u);
}

TEST(SensorAgreement, SensorsThatSeeTheSameWallAgree) {
  Network net;
  // The robot drives on: new rows each time, reported first by one sensor, then the other.
  for (int k = 0; k < 10; ++k) {
    const double t = 0.5 * k;
    const std::string first = k % 2 ? "belt" : "turrets", second = k % 2 ? "turrets" : "belt";
    net.send(first, row(2 * k, 40, 1.5f), t);       // a wall row
    net.send(first, row(2 * k + 1, 40, -1.2f), t);  // free space before it
    net.send(second, row(2 * k, 40, 1.0f), t);      // the same, weaker
    net.send(second, row(2 * k + 1, 40, -0.8f), t);
  }
  for (const SensorJudgement& j : net.agreement.judgements(5.0)) {
    EXPECT_EQ(j.verdict, SensorVerdict::kAgrees) << j.sensor;
    EXPECT_DOUBLE_EQ(j.contradictionShare(), 0.0);
  }
}

// A sensor that starts reporting free space where the others see a wall (a biased or stuck sonar)
// is flagged within time_constant ln(1/(1-threshold)) once all it reports contradicts, and
// cleared within time_constant ln(1/threshold) once it agrees again. Weak opinions are not
// compared.
TEST(SensorAgreement, AContradictingSensorIsFlaggedWithinTheStatedTime) {
  Network net;
  const double fault = 10.0, repair = 20.0, step = 0.5;
  double flagged_at = -1.0, cleared_at = -1.0;
  for (double t = 0.0; t < 30.0; t += step) {
    const auto y = static_cast<std::int32_t>(t / step);  // new ground every step
    net.send("turrets", row(y, 40, 1.2f), t);
    net.send("vision", row(y, 40, 1.2f), t);
    const bool faulty = t >= fault && t < repair;
    const SensorJudgement& j = net.send("belt", row(y, 40, faulty ? -1.5f : 1.5f), t);
    net.send("belt", row(-1, 40, 0.2f), t);  // weak opinions elsewhere: not compared
    if (t < fault && t >= 2.0) {
      ASSERT_EQ(j.verdict, SensorVerdict::kAgrees) << t;
    }
    if (faulty && flagged_at < 0.0 && j.verdict == SensorVerdict::kContradicts) flagged_at = t;
    if (t >= repair && cleared_at < 0.0 && j.verdict == SensorVerdict::kAgrees) cleared_at = t;
  }
  const double tau = net.agreement.params().time_constant_s;
  const double threshold = net.agreement.params().contradiction_threshold;
  ASSERT_GE(flagged_at, fault);
  EXPECT_LE(flagged_at - fault, tau * std::log(1.0 / (1.0 - threshold)) + step);
  ASSERT_GE(cleared_at, repair);
  EXPECT_LE(cleared_at - repair, tau * std::log(1.0 / threshold) + step);
  // The honest sensors stay agreeing throughout (the faulty one is outvoted by the other two).
  for (const SensorJudgement& j : net.agreement.judgements(30.0)) {
    if (j.sensor != "belt") {
      EXPECT_NE(j.verdict, SensorVerdict::kContradicts) << j.sensor;
    }
  }
}

// A biased sonar (its ranges 0.5 m long): it agrees on the free space before the walls, which is
// most of what it reports, but calls the wall cells free. Its overall contradicting share stays
// low; its miss share against the network flags it. A phantom echo in free space is a false alarm.
TEST(SensorAgreement, MissesAndFalseAlarmsAreJudgedApart) {
  Network net;
  // Two passes, each sensor's messages firmer in the second (re-observed cells, compared again).
  for (int pass = 0; pass < 2; ++pass) {
    const double t = 0.5 * pass;
    const float more = 0.2f * static_cast<float>(pass);
    for (std::int32_t y = 0; y < 10; ++y) net.send("turrets", row(y, 40, -1.2f - more), t);
    net.send("turrets", row(10, 40, 1.2f + more), t);  // the wall
    net.send("vision", row(10, 40, 1.2f + more), t);
    for (std::int32_t y = 0; y < 11; ++y) net.send("belt", row(y, 40, -1.4f - more), t);
    net.send("belt", row(15, 40, 1.4f + more), t);   // its "wall", where nobody else looked
    net.send("vision", row(3, 40, 1.0f + more), t);  // a phantom row in the free space
  }
  for (const SensorJudgement& j : net.agreement.judgements(0.5)) {
    if (j.sensor == "belt") {
      EXPECT_LT(j.contradictionShare(), 0.15);
      EXPECT_NEAR(j.missShare(), 1.0, 1e-9);
      EXPECT_EQ(j.verdict, SensorVerdict::kContradicts);
    } else if (j.sensor == "vision") {
      EXPECT_GT(j.falseAlarmShare(), 0.9);
      EXPECT_EQ(j.verdict, SensorVerdict::kContradicts);
    } else {
      EXPECT_EQ(j.verdict, SensorVerdict::kAgrees) << j.sensor;
    }
  }
}

TEST(SensorAgreement, ThePriorCountsAsTheRestOfTheNetwork) {
  Network net;
  for (std::int32_t x = 0; x < 60; ++x) net.map.setPrior({x, 0}, 0.8);  // an a-priori wall
  const SensorJudgement& j = net.send("belt", row(0, 60, -1.5f), 0.0);  // "free"
  EXPECT_EQ(j.verdict, SensorVerdict::kContradicts);
  EXPECT_DOUBLE_EQ(j.misses, 60.0);
  EXPECT_DOUBLE_EQ(j.missShare(), 1.0);
}

TEST(SensorAgreement, CountsFadeWhileASensorIsSilentAndForgetDropsIt) {
  Network net;
  net.send("turrets", row(0, 40, 1.2f), 0.0);
  net.send("belt", row(0, 40, -1.5f), 0.0);
  auto belt = [&](double t) {
    for (const SensorJudgement& j : net.agreement.judgements(t)) {
      if (j.sensor == "belt") return j;
    }
    return SensorJudgement{};
  };
  EXPECT_EQ(belt(0.0).verdict, SensorVerdict::kContradicts);
  EXPECT_NEAR(belt(5.0).misses, 40.0 * std::exp(-1.0), 1e-9);
  EXPECT_EQ(belt(20.0).verdict, SensorVerdict::kUnjudged);  // too few cells remembered
  net.agreement.forget("belt");
  EXPECT_TRUE(belt(0.0).sensor.empty());
}

// A patch that re-sends cells with (nearly) their previous messages, as after the sensor's slow
// forgetting, compares nothing; a cell whose message moved is compared again.
TEST(SensorAgreement, ReSentCellsAreNotComparedAgain) {
  Network net;
  net.send("turrets", row(0, 40, 1.2f), 0.0);
  EXPECT_DOUBLE_EQ(net.send("belt", row(0, 40, -1.5f), 0.0).misses, 40.0);
  EXPECT_DOUBLE_EQ(net.send("belt", row(0, 40, -1.47f), 0.0).misses, 40.0);  // forgotten a bit
  EXPECT_EQ(net.agreement.judgements(0.0).back().compared_total, 40u);
  EXPECT_DOUBLE_EQ(net.send("belt", row(0, 40, 1.5f), 0.0).hits, 40.0);  // re-observed
}

TEST(SensorAgreement, RejectsBadParameters) {
  SensorAgreementParams p;
  p.time_constant_s = 0.0;
  EXPECT_THROW(SensorAgreement{p}, std::invalid_argument);
  p = {};
  p.contradiction_threshold = 1.0;
  EXPECT_THROW(SensorAgreement{p}, std::invalid_argument);
  p = {};
  p.confident_log_ratio = NAN;
  EXPECT_THROW(SensorAgreement{p}, std::invalid_argument);
  p = {};
  p.min_cells = -1.0;
  EXPECT_THROW(SensorAgreement{p}, std::invalid_argument);
  p = {};
  p.min_message_change = NAN;
  EXPECT_THROW(SensorAgreement{p}, std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
