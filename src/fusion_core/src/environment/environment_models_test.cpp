#include "fusion_core/environment/environment_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fusion_core::environment {
namespace {

TEST(EnvironmentModels, LoadsTheVersionedDefaults) {
  const EnvironmentModels m = loadEnvironmentModels(defaultEnvironmentModelsPath());
  EXPECT_NEAR(m.evidence_bound, std::log(19.0), 1e-5);
  EXPECT_DOUBLE_EQ(m.occupied_threshold, 0.64);
  EXPECT_DOUBLE_EQ(m.prior_occupied, 0.5);
  EXPECT_DOUBLE_EQ(m.prior_forgetting.time_constant, 7200.0);  // a map outlives a mission
  EXPECT_DOUBLE_EQ(m.prior_forgetting.period, 1.0);
  const SensorSettings& ring = m.sensor("sonar_ring");
  EXPECT_EQ(ring.kind, "sonar");
  EXPECT_DOUBLE_EQ(ring.forgetting.time_constant, 10.0);
  EXPECT_DOUBLE_EQ(ring.forgetting.period, 1.0);
  EXPECT_DOUBLE_EQ(m.sensor("sonar_turret").forgetting.time_constant, 20.0);
  EXPECT_DOUBLE_EQ(m.sensor("sonar_turret").forgetting.period, 0.6);
  EXPECT_DOUBLE_EQ(m.sensor("sonar_turret").model->positiveReading().occupied, 0.8);
  EXPECT_FALSE(m.sensor("vision").forgetting.enabled());
  EXPECT_FALSE(m.sensor("vision").model->inFieldOfView(0.4));
  // The file's parametric models are the compiled-in defaults.
  const SonarModel sonar;
  EXPECT_EQ(ring.model->reliability(2.0, 0.1).hit, sonar.reliability(2.0, 0.1).hit);
  const VisionModel vision;
  EXPECT_EQ(m.sensor("vision").model->reliability(6.0, 0.1).false_alarm,
            vision.reliability(6.0, 0.1).false_alarm);
  EXPECT_THROW(m.sensor("lidar"), EnvironmentConfigError);
}

TEST(EnvironmentModels, ReadsATabulatedModel) {
  const EnvironmentModels m = parseEnvironmentModels(R"(
sensors:
  laser:
    model: tabulated
    positive_reading: [0.9, 0.1]
    ranges_m: [0, 5]
    angles_deg: [0, 10]
    hit: [[0.99, 0.9], [0.7, 0.6]]
    false_alarm: [[0.01, 0.1], [0.3, 0.4]]
    field_of_view_deg: 20
    forgetting: {time_constant_s: 3.0, period_s: 0.5}
)");
  const SensorSettings& s = m.sensor("laser");
  EXPECT_NEAR(s.model->reliability(2.5, 0.0).hit, 0.845, 1e-6);
  EXPECT_EQ(s.model->reliability(2.5, 0.2).hit, 0.5f);  // 11.5 deg > half of 20 deg
  EXPECT_DOUBLE_EQ(s.forgetting.perPeriod().stay, std::exp(-0.5 / 3.0));
  EXPECT_DOUBLE_EQ(s.model->negativeReading().free, 0.7);  // default mirror reading
}

void expectError(const std::string& yaml, const std::string& fragment) {
  try {
    parseEnvironmentModels(yaml);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const EnvironmentConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(EnvironmentModels, RejectsBadInputWithClearMessages) {
  expectError("sensors: [", "malformed YAML");
  expectError("prior: {occupied: 0.5}", "sensors");
  expectError("sensors: {s: {model: radar}}", "'radar' is not one of");
  expectError("sensors: {s: {model: sonar, hit_near: 0.3}}", "hit_near");
  expectError("sensors: {s: {model: sonar, positive_reading: [.nan, 0.2]}}", "positive_reading");
  expectError("sensors: {s: {model: sonar, positive_reading: [0.7]}}", "positive_reading");
  expectError("sensors: {s: {model: sonar, forgetting: {time_constant_s: 0}}}", "time_constant_s");
  expectError("sensors: {s: {model: sonar, forgetting: {time_constant_s: -2}}}", "time_constant_s");
  expectError("sensors: {s: {model: sonar, half_range_m: abc}}", "expected a number");
  expectError("prior: {occupied: 1.2}\nsensors: {s: {model: sonar}}", "prior.occupied");
  expectError("evidence_bound: -1\nsensors: {s: {model: sonar}}", "evidence_bound");
  expectError(R"(sensors: {t: {model: tabulated, ranges_m: [0, 1], angles_deg: [0],
              hit: [[0.6], [0.4]], false_alarm: [[0.2], [0.5]]}})",
              "must exceed false_alarm");
  expectError(R"(sensors: {t: {model: tabulated, ranges_m: [1, 0], angles_deg: [0],
              hit: [[0.6], [0.6]], false_alarm: [[0.2], [0.2]]}})",
              "strictly increasing");
  expectError("sensors: {t: {model: tabulated, ranges_m: [0], angles_deg: [0], hit: [[0.6]]}}",
              "false_alarm");
  try {
    loadEnvironmentModels("/nonexistent/environment.yaml");
    ADD_FAILURE();
  } catch (const EnvironmentConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

TEST(EnvironmentModels, InfinityDisablesBoundAndForgetting) {
  const EnvironmentModels m = parseEnvironmentModels(R"(
evidence_bound: .inf
sensors: {s: {model: sonar, forgetting: {time_constant_s: .inf, period_s: 1}}}
)");
  EXPECT_TRUE(std::isinf(m.evidence_bound));
  EXPECT_TRUE(m.sensor("s").forgetting.perPeriod().isIdentity());
}

}  // namespace
}  // namespace fusion_core::environment
