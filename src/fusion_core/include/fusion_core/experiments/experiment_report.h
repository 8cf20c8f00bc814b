#pragma once
// The runs of the thesis's section 3.5.2 and their report: tables 3-1..3-9 (markdown and
// CSV, with the thesis's numbers beside ours), the per-run series the plots are made from,
// and a metrics summary.

#include "fusion_core/experiments/fusion_experiment.h"

#include <string>
#include <vector>

namespace fusion_core {
namespace state {

struct ExperimentRun {
  std::string name;   // file prefix: case1, case2_exp1, ...
  std::string title;  // heading in the report
  ScenarioConfig scenario;
  StateFusionConfig config;
  ExperimentResult result;
};

struct ExperimentReport {
  std::vector<ExperimentRun> runs;
  std::string tables;   // markdown
  std::string summary;  // metrics, one line each
};

// Scenario of each run (from the base scenario): the beacon outage and the beacon node's
// receive outage start at slot 300 (t = 30.1 s, inside the 180-degree turn) and last 79
// slots; the compass bias is +20 degrees from t = 20 s.
ScenarioConfig case1Scenario(const ScenarioConfig& base, const StateFusionConfig& config);
ScenarioConfig beaconOutageScenario(const ScenarioConfig& base, const StateFusionConfig& config);
ScenarioConfig receiveOutageScenario(const ScenarioConfig& base, const StateFusionConfig& config);
ScenarioConfig biasedCompassScenario(const ScenarioConfig& base, const StateFusionConfig& config);

// The filter of the biased-compass runs: the compass node skips its own validation (a node
// that fails to validate, so that only its peers' external validation can stop it), with
// R_c = (2 deg)^2 ("one or two degrees", digest 10.3.8) unless one_degree is false: with the
// literal R_c = pi/180 rad^2 (sigma 7.6 deg) a 20-degree bias sits at the 99% gate.
StateFusionConfig biasedCompassConfig(const StateFusionConfig& config, bool one_degree = true);

ExperimentReport runThesisExperiments(const StateFusionConfig& config, const ScenarioConfig& base);

// Writes tables.md, tables_*.csv, <run>_tracks.csv and summary.txt into `directory`
// (created if needed). Throws std::runtime_error if it cannot write.
void writeExperimentReport(const ExperimentReport& report, const std::string& directory);

// The markdown tables of one run (3-1/3-2/3-3 analogues); `thesis` selects the thesis's
// numbers printed beside them: 0 none, 1 Case 1, 2 Case 2 exp. 1, 3 Case 2 exp. 2.
std::string experimentTables(const ExperimentResult& result, int thesis);

}  // namespace state
}  // namespace fusion_core
