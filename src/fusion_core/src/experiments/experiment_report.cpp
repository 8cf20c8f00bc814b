#include "fusion_core/experiments/experiment_report.h"

#include "fusion_core/experiments/thesis_nodes.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fusion_core {
namespace state {

namespace {

constexpr int kOutageStart = 300;

// The thesis's tables (digest 11.2-11.3): internal rejections, then per receiver row
// {not received, valid, rejected, obsolete} per sender (-1 on the diagonal).
struct ThesisTables {
  int internal_rejected[3];
  int pairs[3][3][4];
};

const ThesisTables kThesis[3] = {
    // Case 1: tables 3-1, 3-2, 3-3
    {{1, 5, 0},
     {{{-1, -1, -1, -1}, {5, 565, 6, 23}, {0, 573, 0, 26}},
      {{1, 570, 0, 28}, {-1, -1, -1, -1}, {0, 567, 1, 31}},
      {{1, 572, 0, 26}, {5, 565, 3, 26}, {-1, -1, -1, -1}}}},
    // Case 2 exp. 1: tables 3-4, 3-5, 3-6
    {{1, 5, 0},
     {{{-1, -1, -1, -1}, {84, 489, 6, 20}, {0, 573, 0, 26}},
      {{1, 570, 0, 28}, {-1, -1, -1, -1}, {0, 567, 1, 31}},
      {{1, 572, 0, 26}, {84, 491, 3, 21}, {-1, -1, -1, -1}}}},
    // Case 2 exp. 2: tables 3-7, 3-8, 3-9 (S3<-S1 printed 556, sums to 590)
    {{1, 7, 0},
     {{{-1, -1, -1, -1}, {7, 569, 4, 19}, {0, 579, 0, 20}},
      {{80, 497, 0, 22}, {-1, -1, -1, -1}, {79, 500, 6, 14}},
      {{1, 556, 0, 33}, {7, 553, 9, 30}, {-1, -1, -1, -1}}}},
};

std::string cell(std::uint32_t ours, int thesis) {
  char buf[48];
  if (thesis < 0) {
    std::snprintf(buf, sizeof(buf), "%u", ours);
  } else {
    std::snprintf(buf, sizeof(buf), "%u (%d)", ours, thesis);
  }
  return buf;
}

std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
}

}  // namespace

ScenarioConfig case1Scenario(const ScenarioConfig& base, const StateFusionConfig& config) {
  ScenarioConfig s = base;
  s.beacon_model = config.beacon_model;
  s.beacon_geometry = config.beacon_geometry;
  return s;
}

ScenarioConfig beaconOutageScenario(const ScenarioConfig& base, const StateFusionConfig& config) {
  ScenarioConfig s = case1Scenario(base, config);
  s.beacon_outage_start = kOutageStart;
  s.beacon_outage_slots = 79;
  return s;
}

ScenarioConfig receiveOutageScenario(const ScenarioConfig& base, const StateFusionConfig& config) {
  ScenarioConfig s = case1Scenario(base, config);
  s.beacon_receive_outage_start = kOutageStart;
  s.beacon_receive_outage_slots = 79;
  return s;
}

ScenarioConfig biasedCompassScenario(const ScenarioConfig& base, const StateFusionConfig& config) {
  ScenarioConfig s = case1Scenario(base, config);
  s.compass_bias = 20.0 * M_PI / 180.0;
  s.compass_bias_start = 20.0;
  return s;
}

StateFusionConfig biasedCompassConfig(const StateFusionConfig& config, bool one_degree) {
  StateFusionConfig c = config;
  if (one_degree) c.compass.measurement_variance = {std::pow(2.0 * M_PI / 180.0, 2)};
  c.compass_internal_validation = false;
  return c;
}

std::string experimentTables(const ExperimentResult& r, int thesis) {
  const ThesisTables* th = thesis >= 1 && thesis <= 3 ? &kThesis[thesis - 1] : nullptr;
  std::ostringstream md;
  md << "Internal validation (table 3-1 analogue; thesis in parentheses)\n\n";
  md << "| sensor | slots | readings | rejected | late | missing |\n|---|---|---|---|---|---|\n";
  for (int i = 0; i < 3; ++i) {
    md << "| S" << i + 1 << " " << thesisSensorName(i) << " | " << r.slots[i] << " | "
       << r.own[i].readings << " | "
       << cell(r.own[i].internal_rejected, th ? th->internal_rejected[i] : -1) << " | "
       << r.own[i].late << " | " << r.own[i].missing << " |\n";
  }
  md << "\nExternal validation (table 3-2 analogue): row = receiver; per sender: not received / "
        "validated / rejected / obsolete (thesis in parentheses)\n\n";
  md << "| receiver | from S1 compass | from S2 beacon | from S3 odometer |\n|---|---|---|---|\n";
  for (int i = 0; i < 3; ++i) {
    md << "| S" << i + 1 << " " << thesisSensorName(i);
    for (int j = 0; j < 3; ++j) {
      if (i == j) {
        md << " | -";
        continue;
      }
      const PeerCounters& c = r.counters[i][j];
      static const int kNone[4] = {-1, -1, -1, -1};
      const int* t = th ? th->pairs[i][j] : kNone;
      md << " | " << cell(c.notReceived(r.slots[j]), t[0]) << " / " << cell(c.validated, t[1])
         << " / " << cell(c.rejected, t[2]) << " / " << cell(c.obsolete, t[3]);
    }
    md << " |\n";
  }
  md << "\nObsolete data (table 3-3 analogue), row = receiver, column = sender\n\n";
  md << "| | S1 | S2 | S3 |\n|---|---|---|---|\n";
  for (int i = 0; i < 3; ++i) {
    md << "| S" << i + 1;
    for (int j = 0; j < 3; ++j) {
      md << " | "
         << (i == j ? std::string("-")
                    : cell(r.counters[i][j].obsolete, th ? th->pairs[i][j][3] : -1));
    }
    md << " |\n";
  }
  return md.str();
}

ExperimentReport runThesisExperiments(const StateFusionConfig& config, const ScenarioConfig& base) {
  ExperimentReport report;
  auto add = [&](const std::string& name, const std::string& title, const ScenarioConfig& s,
                 const StateFusionConfig& c) {
    ExperimentRun run;
    run.name = name;
    run.title = title;
    run.scenario = s;
    run.config = c;
    run.result = runThesisExperiment(c, ThesisScenario(s));
    report.runs.push_back(std::move(run));
  };
  add("case1", "Case 1: no faults (tables 3-1, 3-2, 3-3)", case1Scenario(base, config), config);
  add("case2_exp1",
      "Case 2 experiment 1: the beacon loses its signal, slots 300-378 (tables 3-4, 3-5, 3-6)",
      beaconOutageScenario(base, config), config);
  add("case2_exp2",
      "Case 2 experiment 2: the beacon node receives nothing, slots 300-378 (tables 3-7, 3-8, 3-9)",
      receiveOutageScenario(base, config), config);
  add("biased_compass",
      "Biased compass: +20 deg from t = 20 s, compass node without internal validation, "
      "R_c = (2 deg)^2 (not in the thesis)",
      biasedCompassScenario(base, config), biasedCompassConfig(config));
  add("biased_compass_literal_rc",
      "Biased compass as above with the literal R_c = pi/180 rad^2 (sigma 7.6 deg)",
      biasedCompassScenario(base, config), biasedCompassConfig(config, false));
  StateFusionConfig other = config;
  other.variant =
      config.variant == ModelVariant::kShared ? ModelVariant::kPerSensor : ModelVariant::kShared;
  add("case1_other_variant",
      std::string("Case 1 with the other appendix-D variant (") +
          (other.variant == ModelVariant::kShared ? "shared 6-state" : "per-sensor") + ")",
      case1Scenario(base, other), other);

  std::ostringstream md, summary;
  md << "# Thesis experiments (chapter 3.5), seed " << base.seed << "\n\n";
  summary << "run                  node      pos_rms_m  head_rms_deg  max|d_central|_m  "
             "rms|d_central|_m\n";
  for (std::size_t k = 0; k < report.runs.size(); ++k) {
    const ExperimentRun& run = report.runs[k];
    const ExperimentResult& r = run.result;
    md << "## " << run.title << "\n\n" << experimentTables(r, k < 3 ? static_cast<int>(k) + 1 : 0);
    md << "\nPosition / heading RMS error against the truth, and distance to the centralized "
          "filter\n\n| estimate | position RMS (m) | heading RMS (deg) | max / RMS distance to "
          "centralized (m) |\n|---|---|---|---|\n";
    auto row = [&](const std::string& label, const Track& track) {
      const auto d = positionDifference(track, r.centralized);
      const double pos = rmsPositionError(track, r.truth);
      const double head = rmsHeadingError(track, r.truth) * 180.0 / M_PI;
      md << "| " << label << " | " << fmt("%.3f", pos) << " | " << fmt("%.2f", head) << " | "
         << fmt("%.3f", d.first) << " / " << fmt("%.3f", d.second) << " |\n";
      char line[200];
      std::snprintf(line, sizeof(line), "%-20s %-9s %9.3f %13.2f %17.3f %17.3f\n", run.name.c_str(),
                    label.c_str(), pos, head, d.first, d.second);
      summary << line;
    };
    for (int i = 0; i < 3; ++i) row(std::string("S") + std::to_string(i + 1), r.nodes[i]);
    row("central", r.centralized);
    row("selected", r.selected);
    row("alone_S2", r.standalone_beacon);
    md << "| raw beacon readings | " << fmt("%.3f", rmsValue(r.beacon_position_error)) << " | "
       << fmt("%.2f", rmsValue(r.heading_error[kBeaconSensor]) * 180.0 / M_PI)
       << " | |\n| raw odometer readings | " << fmt("%.3f", rmsValue(r.odometer_position_error))
       << " | " << fmt("%.2f", rmsValue(r.heading_error[kOdometerSensor]) * 180.0 / M_PI)
       << " | |\n| raw compass readings | | "
       << fmt("%.2f", rmsValue(r.heading_error[kCompassSensor]) * 180.0 / M_PI) << " | |\n\n";
  }
  report.tables = md.str();
  report.summary = summary.str();
  return report;
}

void writeExperimentReport(const ExperimentReport& report, const std::string& directory) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  fs::create_directories(dir);
  writeFile(dir / "tables.md", report.tables);
  writeFile(dir / "summary.txt", report.summary);
  for (const ExperimentRun& run : report.runs) {
    const ExperimentResult& r = run.result;
    std::ostringstream csv;
    csv << "receiver,sender,slots,not_received,validated,rejected,obsolete,overflow,"
           "not_delivered\n";
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i == j) continue;
        const PeerCounters& c = r.counters[i][j];
        csv << "S" << i + 1 << ",S" << j + 1 << "," << r.slots[j] << ","
            << c.notReceived(r.slots[j]) << "," << c.validated << "," << c.rejected << ","
            << c.obsolete << "," << c.overflow << "," << r.not_delivered[i][j] << "\n";
      }
    }
    csv << "\nsensor,slots,readings,internal_rejected,late,missing\n";
    for (int i = 0; i < 3; ++i) {
      csv << "S" << i + 1 << "," << r.slots[i] << "," << r.own[i].readings << ","
          << r.own[i].internal_rejected << "," << r.own[i].late << "," << r.own[i].missing << "\n";
    }
    writeFile(dir / ("tables_" + run.name + ".csv"), csv.str());

    std::ostringstream tracks;
    tracks << "t,truth_x,truth_y,truth_theta";
    const char* names[] = {"s1", "s2", "s3", "central", "selected", "alone_s2"};
    for (const char* n : names) {
      tracks << "," << n << "_x," << n << "_y," << n << "_theta," << n << "_pxx," << n << "_pyy,"
             << n << "_ptt";
    }
    tracks << ",selected_node\n";
    const Track* list[] = {&r.nodes[0],    &r.nodes[1], &r.nodes[2],
                           &r.centralized, &r.selected, &r.standalone_beacon};
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      tracks << r.t[k] << "," << r.truth[k](0) << "," << r.truth[k](1) << "," << r.truth[k](2);
      for (const Track* tr : list) {
        const auto& m = tr->mean[k];
        const auto& p = tr->covariance[k];
        tracks << "," << m(0) << "," << m(1) << "," << m(2) << "," << p(0, 0) << "," << p(1, 1)
               << "," << p(2, 2);
      }
      tracks << "," << r.selected_node[k] + 1 << "\n";
    }
    writeFile(dir / (run.name + "_tracks.csv"), tracks.str());
  }
}

}  // namespace state
}  // namespace fusion_core
