#include "fusion_core/state/state_fusion_config.h"

#include "fusion_core/experiments/thesis_nodes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_core {
namespace state {
namespace {

TEST(StateFusionConfig, TheShippedFileHoldsTheThesisValues) {
  const StateFusionConfig c = loadStateFusionConfig(FUSION_CORE_STATE_CONFIG);
  EXPECT_EQ(c.variant, ModelVariant::kShared);
  EXPECT_DOUBLE_EQ(c.process.compass_time_constant, 4.0);
  EXPECT_DOUBLE_EQ(c.initial_variance, 1000.0);
  EXPECT_NEAR(c.compass.measurement_variance.at(0), M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(c.beacon.process_noise.at("x"), 14.0);
  EXPECT_DOUBLE_EQ(c.odometer.process_noise.at("y_e"), 8.0);
  EXPECT_EQ(c.node.external_validation, ExternalValidationMethod::kNew);
  EXPECT_NEAR(c.node.internal_gate.threshold(1), 6.634897, 1e-5);
  EXPECT_DOUBLE_EQ(c.node.epsilon, 0.01);
  EXPECT_EQ(c.selection, SelectionRule::kMinDeterminant);
  // The process noise matrices of appendix D (digest 10.3.6).
  const StateMatrix<5> W = processNoiseMatrix<OdometerLayout>(c.odometer);
  EXPECT_DOUBLE_EQ(W(2, 2), 2.0);
  EXPECT_DOUBLE_EQ(W(3, 3), 8.0);
  EXPECT_DOUBLE_EQ(W(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(centralizedProcessNoise(c)(2, 2), 20.0 + 4.0 + 2.0);
}

TEST(StateFusionConfig, OptionsAreRead) {
  const StateFusionConfig c = parseStateFusionConfig(R"(
model_variant: per_sensor
process: {compass_discretisation: exact, bias_model: literal, noise_scaling: dt}
validation: {external_method: rao_simplified, rao_untestable: reject, internal_confidence: 0.95}
timing: {epsilon: 0.02, late_reading_stamp: observation}
selection: {rule: bhattacharyya}
sensors:
  beacon: {model: ranges, emitters: [[0, 0], [5, 5]], emitter_height: 1.5}
)");
  EXPECT_EQ(c.variant, ModelVariant::kPerSensor);
  EXPECT_EQ(c.process.compass_discretisation, CompassDiscretisation::kExact);
  EXPECT_EQ(c.process.bias_model, BiasModel::kLiteral);
  EXPECT_EQ(c.process.noise_scaling, NoiseScaling::kDt);
  EXPECT_EQ(c.node.external_validation, ExternalValidationMethod::kRaoSimplified);
  EXPECT_FALSE(c.node.accept_untestable);
  EXPECT_NEAR(c.node.internal_gate.threshold(1), 3.841459, 1e-5);
  EXPECT_EQ(c.node.late_reading_stamp, LateReadingStamp::kObservation);
  EXPECT_EQ(c.selection, SelectionRule::kBhattacharyya);
  EXPECT_EQ(c.beacon_model, BeaconModel::kRanges);
  EXPECT_DOUBLE_EQ(c.beacon_geometry.emitters[1].y(), 5.0);
  EXPECT_DOUBLE_EQ(c.beacon_geometry.height, 1.5);
  EXPECT_EQ(measurementDim(c, kBeaconSensor), 4);
}

TEST(StateFusionConfig, WrongValuesAreClearErrors) {
  auto message = [](const std::string& yaml) {
    try {
      parseStateFusionConfig(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("model_variant: both").find("model_variant"), std::string::npos);
  EXPECT_NE(message("validation: {internal_confidence: 1.5}").find("internal_confidence"),
            std::string::npos);
  EXPECT_NE(message("sensors: {compass: {measurement_variance: [1, 2]}}").find("expected 1"),
            std::string::npos);
  EXPECT_NE(message("sensors: {beacon: {process_noise: {z: 1}}}").find("unknown state"),
            std::string::npos);
  EXPECT_NE(message("timing: {epsilon: -1}").find("epsilon"), std::string::npos);
  EXPECT_NE(message("process: [1, 2").find("state fusion config"), std::string::npos);
  EXPECT_THROW(loadStateFusionConfig("/nonexistent/state_fusion.yaml"), ConfigError);
}

TEST(StateFusionConfig, TheRobotSectionIsReadAndChecked) {
  const StateFusionConfig shipped = loadStateFusionConfig(FUSION_CORE_STATE_CONFIG);
  EXPECT_EQ(shipped.robot.layout, StateLayoutChoice::kUnicycle);
  EXPECT_EQ(shipped.robot.process.noise_scaling, NoiseScaling::kIntegrated);
  EXPECT_EQ(shipped.process.noise_scaling, NoiseScaling::kDtSquared);  // the thesis's tables
  EXPECT_DOUBLE_EQ(shipped.node.future_tolerance, 0.5);
  EXPECT_TRUE(shipped.robot.gnss_datum_from_first_fix);
  EXPECT_EQ(shipped.robot.measurements.at(MeasurementKind::kGnssPosition).source,
            CovarianceSource::kReading);
  const StateFusionConfig c = parseStateFusionConfig(R"(
timing: {future_tolerance: 0.2}
robot:
  state_layout: velocity
  process:
    noise_scaling: dt
    noise_density: {v: 0.5, omega: 0.1}
    control_noise_density: {speed: 0.3}
    initial_variance: {x: 1000.0}
  measurements:
    planar_pose: {variance: [0.1, 0.2, 0.3], covariance: fixed, override: [.nan, 0.5, .nan],
                  floor: [0.01, 0.01, 0.001]}
    gnss_position: {variance: [1.0, 1.0], floor: []}
  gnss_datum: [40.4, -3.7, 650.0]
)");
  EXPECT_DOUBLE_EQ(c.node.future_tolerance, 0.2);
  EXPECT_EQ(c.robot.layout, StateLayoutChoice::kVelocity);
  EXPECT_EQ(c.robot.process.noise_scaling, NoiseScaling::kDt);
  EXPECT_DOUBLE_EQ(c.robot.process_noise_density.at("v"), 0.5);
  EXPECT_DOUBLE_EQ(c.robot.process.speed_noise_density, 0.3);
  EXPECT_DOUBLE_EQ(c.robot.initial_variance.at("x"), 1000.0);
  const MeasurementNoiseConfig& pose = c.robot.measurements.at(MeasurementKind::kPlanarPose);
  EXPECT_EQ(pose.source, CovarianceSource::kFixed);
  EXPECT_DOUBLE_EQ(pose.variance.at(2), 0.3);
  EXPECT_TRUE(std::isnan(pose.override_variance.at(0)));
  EXPECT_DOUBLE_EQ(pose.override_variance.at(1), 0.5);
  EXPECT_FALSE(c.robot.gnss_datum_from_first_fix);
  EXPECT_DOUBLE_EQ(c.robot.gnss_datum.latitude, 40.4);
  const StateMatrix<5> W = diagonalFromNames<VelocityLayout>(c.robot.process_noise_density, 0.0);
  EXPECT_DOUBLE_EQ(W(3, 3), 0.5);
  EXPECT_DOUBLE_EQ(W(4, 4), 0.1);

  for (const char* bad : {
           "robot: {state_layout: holonomic}",
           "robot: {process: {noise_density: {z: 1.0}}}",
           "robot: {process: {initial_variance: {x: 0.0}}}",
           "robot: {measurements: {planar_pose: {variance: [0.1, 0.1]}}}",
           "robot: {measurements: {yaw: {variance: [0.1], floor: [0.1, 0.1]}}}",
           "robot: {measurements: {yaw: {variance: [0.1], override: [-1.0]}}}",
           "robot: {measurements: {sonar: {variance: [0.1]}}}",
           "robot: {gnss_datum: [95.0, 0.0, 0.0]}",
           "timing: {future_tolerance: -1.0}",
       }) {
    EXPECT_THROW(parseStateFusionConfig(bad), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
