#include "fusion_core/environment/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fusion_core::environment {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double gap(const Reliability& r) { return double(r.hit) - double(r.false_alarm); }

// Claim 26: P(+|occ) > P(+|free) for every sensor, distance and angle in the field of view.
TEST(SensorModel, HitExceedsFalseAlarmEverywhere) {
  const SonarModel sonar;
  const VisionModel vision;
  for (const SensorModel* m :
       {static_cast<const SensorModel*>(&sonar), static_cast<const SensorModel*>(&vision)}) {
    for (double r = 0.0; r <= 100.0; r += 0.05) {
      for (double a = 0.0; a <= 22.5; a += 2.5) {
        const Reliability rel = m->reliability(r, a * kDeg);
        EXPECT_GT(rel.hit, rel.false_alarm) << r << " m " << a << " deg";
        EXPECT_GE(rel.false_alarm, 0.0f);
        EXPECT_LE(rel.hit, 1.0f);
      }
    }
  }
}

TEST(SensorModel, BothTendToHalfWithDistance) {
  const SonarModel sonar;
  const VisionModel vision;
  double previous_sonar = 1.0, previous_vision = 1.0;
  for (double r = 0.0; r <= 50.0; r += 0.5) {
    EXPECT_LT(gap(sonar.reliability(r, 0.0)), previous_sonar + 1e-12);
    EXPECT_LT(gap(vision.reliability(r, 0.0)), previous_vision + 1e-12);
    previous_sonar = gap(sonar.reliability(r, 0.0));
    previous_vision = gap(vision.reliability(r, 0.0));
  }
  EXPECT_LT(gap(sonar.reliability(1000.0, 0.0)), 1e-4);
  EXPECT_LT(gap(vision.reliability(1000.0, 0.0)), 1e-4);
  EXPECT_NEAR(sonar.reliability(1000.0, 0.0).hit, 0.5, 1e-4);
}

// Thesis 4.5.2: sonar better at short range, vision at long range, crossover about 5 m.
TEST(SensorModel, SonarVisionCrossoverNearFiveMetres) {
  const SonarModel sonar;
  const VisionModel vision;
  for (double r : {0.3, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 4.7}) {
    EXPECT_GT(sonar.reliability(r, 0.0).hit, vision.reliability(r, 0.0).hit) << r;
    EXPECT_LT(sonar.reliability(r, 0.0).false_alarm, vision.reliability(r, 0.0).false_alarm) << r;
  }
  for (double r : {5.3, 7.0, 10.0, 20.0}) {
    EXPECT_LT(sonar.reliability(r, 0.0).hit, vision.reliability(r, 0.0).hit) << r;
    EXPECT_GT(sonar.reliability(r, 0.0).false_alarm, vision.reliability(r, 0.0).false_alarm) << r;
  }
}

TEST(SensorModel, OffAxisDegradesAndVisionHasAFieldOfView) {
  const SonarModel sonar;
  const VisionModel vision;
  EXPECT_LT(gap(sonar.reliability(1.0, 10 * kDeg)), gap(sonar.reliability(1.0, 0.0)));
  EXPECT_DOUBLE_EQ(gap(sonar.reliability(1.0, -10 * kDeg)), gap(sonar.reliability(1.0, 10 * kDeg)));
  EXPECT_LT(gap(vision.reliability(3.0, 20 * kDeg)), gap(vision.reliability(3.0, 0.0)));
  EXPECT_TRUE(vision.inFieldOfView(22 * kDeg));
  EXPECT_FALSE(vision.inFieldOfView(23 * kDeg));
  EXPECT_EQ(gap(vision.reliability(3.0, 30 * kDeg)), 0.0);
}

TEST(SensorModel, BadQueriesAreUninformative) {
  const SonarModel sonar;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Reliability r :
       {sonar.reliability(nan, 0.0), sonar.reliability(-1.0, 0.0), sonar.reliability(1.0, nan)}) {
    EXPECT_EQ(r.hit, 0.5f);
    EXPECT_EQ(r.false_alarm, 0.5f);
  }
}

TEST(SensorModel, ReadingsAreValidated) {
  EXPECT_EQ(SonarModel().reading(true).occupied, 0.7);
  EXPECT_EQ(SonarModel().reading(false).free, 0.7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SonarModel(defaultSonarReliability(), {nan, 0.2}, {0.2, 0.7}),
               std::invalid_argument);
  EXPECT_THROW(SonarModel(defaultSonarReliability(), {-0.7, 0.2}, {0.2, 0.7}),
               std::invalid_argument);
  EXPECT_THROW(SonarModel(defaultSonarReliability(), {0.2, 0.7}, {0.2, 0.7}),
               std::invalid_argument);
  DecayingReliability bad = defaultSonarReliability();
  bad.hit_near = 0.4;
  EXPECT_THROW(SonarModel{bad}, std::invalid_argument);
  bad = defaultSonarReliability();
  bad.half_range = -1.0;
  EXPECT_THROW(SonarModel{bad}, std::invalid_argument);
}

ReliabilityTable smallTable() {
  ReliabilityTable t;
  t.ranges = {0.0, 2.0, 4.0};
  t.angles = {0.0, 20 * kDeg};
  t.hit = {{0.9, 0.8}, {0.8, 0.7}, {0.6, 0.55}};
  t.false_alarm = {{0.1, 0.2}, {0.2, 0.3}, {0.4, 0.45}};
  return t;
}

TEST(TabulatedSensorModel, InterpolatesBilinearly) {
  const TabulatedSensorModel m(smallTable(), {0.7, 0.2}, {0.2, 0.7});
  EXPECT_NEAR(m.reliability(0.0, 0.0).hit, 0.9, 1e-6);
  EXPECT_NEAR(m.reliability(1.0, 0.0).hit, 0.85, 1e-6);
  EXPECT_NEAR(m.reliability(1.0, 10 * kDeg).hit, (0.9 + 0.8 + 0.8 + 0.7) / 4, 1e-6);
  EXPECT_NEAR(m.reliability(3.0, -10 * kDeg).false_alarm, (0.2 + 0.3 + 0.4 + 0.45) / 4, 1e-6);
  // Held beyond the ends of the axes.
  EXPECT_NEAR(m.reliability(10.0, 0.0).hit, 0.6, 1e-6);
  EXPECT_NEAR(m.reliability(1.0, 40 * kDeg).false_alarm, 0.25, 1e-6);
}

TEST(TabulatedSensorModel, RejectsMalformedTables) {
  const auto expect_error = [](ReliabilityTable t, const std::string& fragment) {
    try {
      TabulatedSensorModel m(std::move(t), {0.7, 0.2}, {0.2, 0.7});
      ADD_FAILURE() << "accepted a table that should fail with: " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  ReliabilityTable t = smallTable();
  t.ranges = {0.0, 2.0, 2.0};
  expect_error(t, "strictly increasing");
  t = smallTable();
  t.angles = {};
  expect_error(t, "empty");
  t = smallTable();
  t.hit[1] = {0.8};
  expect_error(t, "expected one per angle");
  t = smallTable();
  t.hit.pop_back();
  expect_error(t, "expected one per range");
  t = smallTable();
  t.hit[2][1] = 1.5;
  expect_error(t, "probability in [0, 1]");
  t = smallTable();
  t.false_alarm[0][0] = std::nan("");
  expect_error(t, "probability in [0, 1]");
  t = smallTable();
  t.false_alarm[2][0] = 0.6;
  expect_error(t, "must exceed false_alarm");
}

}  // namespace
}  // namespace fusion_core::environment
