#pragma once
// The beacon board: ranges from the robot-mounted receivers (robot.yaml) to the fixed emitters.

#include <cstdint>
#include <functional>
#include <vector>

#include "robot_driver/boards/board_link.h"

namespace robot_driver {
namespace boards {

struct BeaconBoardConfig {
  std::size_t receivers = 0;  // entries of robot.yaml beacon_receivers.units
  std::size_t emitters = 2;   // entries of the world's beacons.yaml
  double max_range = 30.0;    // m; longer ranges are rejected as implausible
  BoardLinkConfig link;
};

struct BeaconRangeOutput {
  double stamp = 0.0;
  uint8_t receiver = 0;
  uint8_t emitter = 0;
  double range = 0.0;  // m
};

class BeaconBoard {
 public:
  BeaconBoard(const BeaconBoardConfig& config,
              std::function<void(const BeaconRangeOutput&)> on_range);

  void onBytes(const uint8_t* data, std::size_t size, double receive_time);
  std::vector<uint8_t> identRequest();
  LinkStats stats() const { return link_.stats(); }
  // Readings the board flagged invalid (occluded emitter, no signal), by receiver.
  const diagnostics::EventCounter& noSignal() const { return no_signal_; }

 private:
  void onFrame(const protocol::Frame& frame, double receive_time);

  BeaconBoardConfig config_;
  std::function<void(const BeaconRangeOutput&)> on_range_;
  BoardLink link_;
  diagnostics::EventCounter no_signal_;
};

}  // namespace boards
}  // namespace robot_driver
