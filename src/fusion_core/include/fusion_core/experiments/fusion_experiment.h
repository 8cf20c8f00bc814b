#pragma once
// The thesis's experiments (3.5.2) as a deterministic discrete-event run: three nodes (S1
// compass, S2 beacon, S3 odometers) exchange contributions with random communication delays,
// each assimilating at the end of its listen window; a centralized EKF sees every reading at
// once; a standalone beacon node sees only its own. The results are the rows of tables
// 3-1..3-9, the estimated trajectories and the covariances over time.

#include "fusion_core/experiments/thesis_scenario.h"
#include "fusion_core/state/best_estimate_selector.h"
#include "fusion_core/state/fusion_node.h"
#include "fusion_core/state/state_fusion_config.h"

#include <array>
#include <cstdint>
#include <vector>

namespace fusion_core {
namespace state {

struct Track {
  std::vector<Eigen::Vector3d> mean;
  std::vector<Eigen::Matrix3d> covariance;
};

struct ExperimentResult {
  // Record times (one per slot, after every node's listen window: the latest update of the
  // slot among the nodes and the centralized filter) and the truth there.
  std::vector<double> t;
  std::vector<Eigen::Vector3d> truth;
  std::array<Track, 3> nodes;
  Track centralized;
  Track standalone_beacon;  // the beacon node with no peers (Fig. 3-11)
  Track selected;           // the best estimate by the configured rule
  std::vector<int> selected_node;
  // Own readings: table 3-1 (and late / obsolete / missing).
  std::array<NodeStats, 3> own{};
  // counters[receiver][sender]: tables 3-2 and 3-3.
  std::array<std::array<PeerCounters, 3>, 3> counters{};
  std::array<std::uint32_t, 3> slots{};
  // What the receiver could not have received, from the simulation's side: the sender's
  // slots without a contribution plus the messages the network did not deliver.
  std::array<std::array<std::uint32_t, 3>, 3> not_delivered{};
  // Own-reading NIS of the validated readings (consistency), per node.
  std::array<std::vector<double>, 3> nis;
  // Raw sensor errors at their stamps: beacon and odometer positions, all three headings.
  std::vector<double> beacon_position_error;
  std::vector<double> odometer_position_error;
  std::array<std::vector<double>, 3> heading_error;
  std::uint32_t centralized_rejected = 0;
};

// Runs one experiment with the filter parameters `config` on `scenario`.
ExperimentResult runThesisExperiment(const StateFusionConfig& config,
                                     const ThesisScenario& scenario);

// Metrics over the record times.
double rmsPositionError(const Track& track, const std::vector<Eigen::Vector3d>& truth);
double rmsHeadingError(const Track& track, const std::vector<Eigen::Vector3d>& truth);
double rmsValue(const std::vector<double>& values);
// Max and RMS of the position difference between two tracks.
std::pair<double, double> positionDifference(const Track& a, const Track& b);

}  // namespace state
}  // namespace fusion_core
