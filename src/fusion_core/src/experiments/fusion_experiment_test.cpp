// The thesis's experimental claims (3.5.2; digest 18, claims 9-13) on the deterministic
// harness runs. Each run takes a few milliseconds.
#include "fusion_core/experiments/experiment_report.h"

#include "fusion_core/experiments/thesis_nodes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_core {
namespace state {
namespace {

StateFusionConfig defaults() { return loadStateFusionConfig(FUSION_CORE_STATE_CONFIG); }

ExperimentResult run(const StateFusionConfig& config, const ScenarioConfig& scenario) {
  return runThesisExperiment(config, ThesisScenario(scenario));
}

void expectAccountingIdentity(const ExperimentResult& r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const PeerCounters& c = r.counters[i][j];
      // Every received contribution was classified exactly once ...
      EXPECT_EQ(c.received, c.validated + c.rejected + c.obsolete + c.overflow) << i << j;
      // ... and what was not received is exactly what the network did not deliver.
      EXPECT_EQ(c.notReceived(r.slots[j]), r.not_delivered[i][j]) << i << " <- " << j;
      EXPECT_EQ(c.notReceived(r.slots[j]) + c.validated + c.rejected + c.obsolete + c.overflow,
                r.slots[j]);
    }
  }
}

TEST(ThesisExperiments, Case1CountsPrecisionAndCentralizedTolerance) {
  const StateFusionConfig config = defaults();
  const ExperimentResult r = run(config, case1Scenario(ScenarioConfig{}, config));
  expectAccountingIdentity(r);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.slots[i], 599u);
    // Internal rejections: a few at most (thesis 1, 5, 0).
    EXPECT_LT(r.own[i].internal_rejected, 0.02 * 599);
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const PeerCounters& c = r.counters[i][j];
      EXPECT_LT(c.rejected, 0.02 * 599) << i << " <- " << j;  // thesis 0-6
      EXPECT_GT(c.obsolete, 0.01 * 599) << i << " <- " << j;  // thesis 23-31, ~4%
      EXPECT_LT(c.obsolete, 0.08 * 599) << i << " <- " << j;
      // "Not received from j" = j's internal rejections when nothing is lost (claim 9).
      EXPECT_EQ(c.notReceived(599), r.own[j].internal_rejected);
    }
  }
  // Each node beats the best single sensor (raw beacon or odometer positions).
  const double best_sensor =
      std::min(rmsValue(r.beacon_position_error), rmsValue(r.odometer_position_error));
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(rmsPositionError(r.nodes[i], r.truth), best_sensor) << "node S" << i + 1;
  }
  // Stated tolerance to the centralized filter. With appendix D's per-node Q (the default)
  // the nodes are not the centralized filter (its Q is the sum): RMS distance <= 0.15 m,
  // max <= 0.5 m. With every node on the centralized Q, only asynchrony, obsolete data and
  // rejections separate them: RMS <= 0.06 m, max <= 0.45 m (start-up transient).
  for (int i = 0; i < 3; ++i) {
    const auto d = positionDifference(r.nodes[i], r.centralized);
    EXPECT_LT(d.second, 0.15) << "node S" << i + 1;
    EXPECT_LT(d.first, 0.5) << "node S" << i + 1;
  }
  StateFusionConfig shared = config;
  shared.shared_model_uses_central_noise = true;
  const ExperimentResult s = run(shared, case1Scenario(ScenarioConfig{}, shared));
  for (int i = 0; i < 3; ++i) {
    const auto d = positionDifference(s.nodes[i], s.centralized);
    EXPECT_LT(d.second, 0.06) << "node S" << i + 1;
    EXPECT_LT(d.first, 0.45) << "node S" << i + 1;
    EXPECT_LT(rmsPositionError(s.nodes[i], s.truth), best_sensor) << "node S" << i + 1;
  }
  // The compass node sees only theta_c and still has a bounded full-state estimate (claim 2).
  EXPECT_LT(r.nodes[kCompassSensor].covariance.back()(0, 0), 0.05);
}

TEST(ThesisExperiments, Case2Exp1StandaloneBeaconDivergesDistributedStaysBounded) {
  const StateFusionConfig config = defaults();
  const ScenarioConfig scenario = beaconOutageScenario(ScenarioConfig{}, config);
  const ExperimentResult r = run(config, scenario);
  const ExperimentResult case1 = run(config, case1Scenario(ScenarioConfig{}, config));
  expectAccountingIdentity(r);
  const int begin = scenario.beacon_outage_start;
  const int end = begin + scenario.beacon_outage_slots;
  EXPECT_EQ(r.own[kBeaconSensor].missing, 79u);
  // Standalone: the covariance grows through the outage, without bound.
  const auto& alone = r.standalone_beacon.covariance;
  for (int k = begin + 1; k < end; ++k) {
    EXPECT_GT(alone[k](0, 0), alone[k - 1](0, 0)) << "slot " << k;
  }
  EXPECT_GT(alone[end - 1](0, 0), 100.0 * alone[begin - 1](0, 0));
  EXPECT_GT(alone[end - 1](0, 0), 10.0);
  // Distributed: bounded, and the error within 3 sigma throughout.
  double worst = 0.0;
  for (int k = begin; k < end; ++k) {
    const auto& P = r.nodes[kBeaconSensor].covariance[k];
    const Eigen::Vector3d e = r.nodes[kBeaconSensor].mean[k] - r.truth[k];
    worst = std::max(worst, P(0, 0));
    EXPECT_LE(std::fabs(e(0)), 3.0 * std::sqrt(P(0, 0))) << "slot " << k;
    EXPECT_LE(std::fabs(e(1)), 3.0 * std::sqrt(P(1, 1))) << "slot " << k;
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_LT(worst, 0.05 * alone[end - 1](0, 0));
  // Not received from S2 = its internal rejections + the 79 missing slots; the healthy pair's
  // exchanges are those of Case 1 (claim 11).
  EXPECT_EQ(r.counters[kCompassSensor][kBeaconSensor].notReceived(599),
            79u + r.own[kBeaconSensor].internal_rejected);
  for (auto [i, j] :
       {std::pair{kCompassSensor, kOdometerSensor}, {kOdometerSensor, kCompassSensor}}) {
    EXPECT_NEAR(r.counters[i][j].validated, case1.counters[i][j].validated, 3);
    EXPECT_NEAR(r.counters[i][j].obsolete, case1.counters[i][j].obsolete, 3);
  }
}

TEST(ThesisExperiments, Case2Exp2BeaconNodeWithoutIncomingMessages) {
  const StateFusionConfig config = defaults();
  const ScenarioConfig scenario = receiveOutageScenario(ScenarioConfig{}, config);
  const ExperimentResult r = run(config, scenario);
  const ExperimentResult case1 = run(config, case1Scenario(ScenarioConfig{}, config));
  expectAccountingIdentity(r);
  // About 79 messages from each peer not received (thesis 80 and 79).
  for (int j : {kCompassSensor, kOdometerSensor}) {
    const std::uint32_t lost = r.counters[kBeaconSensor][j].notReceived(599);
    EXPECT_GE(lost, 77u + r.own[j].internal_rejected);
    EXPECT_LE(lost, 81u + r.own[j].internal_rejected);
  }
  // During the outage S2 runs on its own sensor: larger covariance than with assimilation.
  const int begin = scenario.beacon_receive_outage_start + 5;
  const int end = scenario.beacon_receive_outage_start + scenario.beacon_receive_outage_slots;
  int larger = 0;
  for (int k = begin; k < end; ++k) {
    if (r.nodes[kBeaconSensor].covariance[k](0, 0) >
        case1.nodes[kBeaconSensor].covariance[k](0, 0)) {
      ++larger;
    }
  }
  EXPECT_GT(larger, 0.9 * (end - begin));
  // The others keep validating each other and S2.
  EXPECT_GT(r.counters[kCompassSensor][kBeaconSensor].validated, 550u);
  EXPECT_GT(r.counters[kOdometerSensor][kCompassSensor].validated, 550u);
}

TEST(ThesisExperiments, BiasedCompassIsRejectedByItsPeers) {
  const StateFusionConfig config = biasedCompassConfig(defaults());
  const ScenarioConfig scenario = biasedCompassScenario(ScenarioConfig{}, defaults());
  const ExperimentResult r = run(config, scenario);
  const ExperimentResult clean = run(config, case1Scenario(ScenarioConfig{}, defaults()));
  expectAccountingIdentity(r);
  int after = 0;
  for (double t : r.t) after += t >= scenario.compass_bias_start ? 1 : 0;
  for (int i : {kBeaconSensor, kOdometerSensor}) {
    // Nearly every biased contribution is rejected (the clean run rejects almost none).
    EXPECT_GT(r.counters[i][kCompassSensor].rejected, 0.85 * after) << "receiver S" << i + 1;
    EXPECT_LT(clean.counters[i][kCompassSensor].rejected, 0.02 * 599);
    // The peers' heading error stays bounded: no worse than without the fault.
    EXPECT_LT(rmsHeadingError(r.nodes[i], r.truth),
              1.1 * rmsHeadingError(clean.nodes[i], clean.truth));
  }
}

TEST(ThesisExperiments, PerSensorVariantRunsTheSameExperiments) {
  StateFusionConfig config = defaults();
  config.variant = ModelVariant::kPerSensor;
  const ExperimentResult r = run(config, beaconOutageScenario(ScenarioConfig{}, config));
  expectAccountingIdentity(r);
  const double best_sensor = rmsValue(r.beacon_position_error);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(rmsPositionError(r.nodes[i], r.truth), 1.5 * best_sensor) << "node S" << i + 1;
  }
}

TEST(ThesisExperiments, RaosTestIsSelectableAndCannotTestTheCompass) {
  for (auto method : {ExternalValidationMethod::kRao, ExternalValidationMethod::kRaoSimplified}) {
    StateFusionConfig config = defaults();
    config.node.external_validation = method;
    const ExperimentResult r = run(config, case1Scenario(ScenarioConfig{}, config));
    expectAccountingIdentity(r);
    for (int i : {kBeaconSensor, kOdometerSensor}) {
      // Every compass contribution is untestable with Rao's n x n S (rank 1 < 6) ...
      const PeerCounters& c = r.counters[i][kCompassSensor];
      EXPECT_EQ(c.untestable, c.validated + c.rejected);
      EXPECT_GT(c.untestable, 500u);
    }
    // ... and in the shared 6-state model every sensor is (rank 3 < 6); in the per-sensor
    // model the beacon pose has full rank 3 over (x, y, theta) and is tested.
    EXPECT_GT(r.counters[kCompassSensor][kBeaconSensor].untestable, 500u);
    StateFusionConfig per_sensor = config;
    per_sensor.variant = ModelVariant::kPerSensor;
    const ExperimentResult b = run(per_sensor, case1Scenario(ScenarioConfig{}, per_sensor));
    EXPECT_EQ(b.counters[kCompassSensor][kBeaconSensor].untestable, 0u);
    EXPECT_GT(b.counters[kCompassSensor][kBeaconSensor].validated, 500u);
    config.node.accept_untestable = false;
    const ExperimentResult strict = run(config, case1Scenario(ScenarioConfig{}, config));
    EXPECT_EQ(strict.counters[kBeaconSensor][kCompassSensor].validated, 0u);
  }
}

TEST(ThesisExperiments, SameSeedSameResult) {
  const StateFusionConfig config = defaults();
  const ExperimentResult a = run(config, case1Scenario(ScenarioConfig{}, config));
  const ExperimentResult b = run(config, case1Scenario(ScenarioConfig{}, config));
  EXPECT_EQ(a.nodes[0].mean.back(), b.nodes[0].mean.back());
  ScenarioConfig other;
  other.seed = 7;
  const ExperimentResult c = run(config, case1Scenario(other, config));
  EXPECT_NE(a.nodes[0].mean.back(), c.nodes[0].mean.back());
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
