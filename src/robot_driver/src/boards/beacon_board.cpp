#include "robot_driver/boards/beacon_board.h"

namespace robot_driver {
namespace boards {

namespace p = protocol;

BeaconBoard::BeaconBoard(const BeaconBoardConfig& config,
                         std::function<void(const BeaconRangeOutput&)> on_range)
    : config_(config),
      on_range_(std::move(on_range)),
      link_(p::BoardId::kBeacon, config.link,
            [this](const p::Frame& f, double t) { onFrame(f, t); }) {}

void BeaconBoard::onBytes(const uint8_t* data, std::size_t size, double receive_time) {
  link_.onBytes(data, size, receive_time);
}

void BeaconBoard::onFrame(const p::Frame& f, double receive_time) {
  if (f.type != p::msg::kBeaconRange) {
    return link_.reject("unknown message type " + std::to_string(f.type));
  }
  const auto d = p::decodeBeaconRange(f.payload);
  if (!d.ok()) return link_.reject(std::string("BEACON_RANGE: ") + p::payloadErrorName(d.error));
  const p::BeaconRange& m = *d.value;
  if (m.receiver >= config_.receivers) {
    return link_.reject("BEACON_RANGE: receiver " + std::to_string(m.receiver) +
                        " is not in robot.yaml");
  }
  if (m.emitter >= config_.emitters) {
    return link_.reject("BEACON_RANGE: emitter " + std::to_string(m.emitter) +
                        " is not in the beacon map");
  }
  if (!m.valid) {
    no_signal_.add("receiver " + std::to_string(m.receiver) + ", emitter " +
                   std::to_string(m.emitter));
    return;
  }
  BeaconRangeOutput out;
  out.stamp = link_.stamp(m.time_us, receive_time);
  out.receiver = m.receiver;
  out.emitter = m.emitter;
  out.range = m.range_mm * 1e-3;
  if (out.range > config_.max_range) return link_.reject("BEACON_RANGE: range beyond max_range");
  if (on_range_) on_range_(out);
}

std::vector<uint8_t> BeaconBoard::identRequest() { return link_.identRequest(); }

}  // namespace boards
}  // namespace robot_driver
