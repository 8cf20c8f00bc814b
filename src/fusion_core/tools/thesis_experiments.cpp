// The thesis-experiments harness (thesis 3.5): runs Case 1, Case 2 experiments 1 and 2 (and
// the biased-compass run) with a fixed seed and writes the analogues of tables 3-1..3-9 and
// the CSV series that scripts/plot_thesis_experiments.py turns into PNGs.
//
//   fusion_core_thesis_experiments [--config state_fusion.yaml] [--output DIR] [--seed N]
#include "fusion_core/experiments/experiment_report.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace fusion_core::state;
  std::string config_path = FUSION_CORE_STATE_CONFIG;
  std::string output = "output/thesis";
  long seed = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--config" || arg == "--output" || arg == "--seed") && i + 1 < argc) {
      const std::string value = argv[++i];
      if (arg == "--config") config_path = value;
      if (arg == "--output") output = value;
      if (arg == "--seed") seed = std::strtol(value.c_str(), nullptr, 10);
    } else {
      std::cerr << "usage: " << argv[0] << " [--config FILE] [--output DIR] [--seed N]\n";
      return 2;
    }
  }
  try {
    const StateFusionConfig config = loadStateFusionConfig(config_path);
    ScenarioConfig scenario;
    if (seed >= 0) scenario.seed = static_cast<std::uint32_t>(seed);
    const ExperimentReport report = runThesisExperiments(config, scenario);
    writeExperimentReport(report, output);
    std::cout << report.summary;
    std::cout << "wrote " << output << "\n";
  } catch (const std::exception& e) {
    std::cerr << "thesis_experiments: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
