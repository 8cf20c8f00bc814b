#pragma once
// The state fusion of a recorded bag, offline (fusion_state_offline): the same nodes
// (StateFusionCore, the same logical-sensor plugins and filter) and the same selector output
// (SelectorOutput) as the nodelets, configured by the same YAML, fed from the bag with the
// rosbag C++ API in bag-time order, without a ROS master. Deterministic: every message is
// handled at its bag time, in bag order; a node's contributions reach its peers (in node
// order) right after the message that produced them; the nodes' listen-window cycles and the
// selector's ticks run at t0 + k * period of bag time (t0: the first message), cycles before
// the selector at the same instant and both before a message of that instant.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fusion_nodes {

struct OfflineOptions {
  std::string config;                           // the nodes' YAML (state_fusion_nodes.yaml format)
  std::string filter_config;                    // state_filter.yaml, every node's filter_config
  std::string selector_config;                  // best_estimate_selector.yaml; empty: its defaults
  std::vector<std::string> nodes;               // empty: every block of `config` with a sensor/type
  std::string start_pose_file;                  // a world.yaml whose start replaces initial_pose
  std::optional<Eigen::Vector3d> initial_pose;  // x, y, yaw (wins over start_pose_file)
  // node/key=value settings (value in YAML), e.g. beacons/sensor/beacons_file=...
  std::vector<std::pair<std::string, std::string>> settings;
  std::string fusion_namespace = "/fusion";  // the nodes' namespace (robot topics are above)
  std::string input;                         // bag to read
  std::string output_bag;                    // empty: none
  std::string output_csv;                    // empty: none
  bool progress = false;                     // a progress bar on stderr
};

struct OfflineStats {
  std::uint64_t messages = 0;         // bag messages read
  std::uint64_t sensor_messages = 0;  // handled by a node (sensor or control input)
  std::uint64_t type_mismatches = 0;  // a topic with another type than its node expects
  std::uint64_t tf_messages = 0;
  std::uint64_t contributions = 0;  // sent by the nodes
  std::uint64_t cycles = 0;         // node cycles run
  std::uint64_t estimates = 0;      // node estimates written
  std::uint64_t outputs = 0;        // selector outputs (CSV rows)
  double bag_seconds = 0.0;         // bag time covered
  double wall_seconds = 0.0;
};

// Throws std::runtime_error (a bad option, parameter, plugin or bag).
OfflineStats runOfflineFusion(const OfflineOptions& options);

}  // namespace fusion_nodes
