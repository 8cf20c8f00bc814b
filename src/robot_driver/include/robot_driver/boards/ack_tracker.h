#pragma once
// Matches the boards' acknowledgements to the commands the driver sent, so that a service
// call can wait for its board's answer. Thread-safe: the transport thread resolves, the
// caller's thread waits.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>

#include "robot_driver/protocol/board_messages.h"

namespace robot_driver {
namespace boards {

class AckTracker {
 public:
  // Call before the command's bytes are sent.
  void expect(uint8_t type, uint8_t sequence);
  // An acknowledgement arrived; false if nobody expected it (late or spurious).
  bool resolve(const protocol::Ack& ack);
  // Waits for the answer to (type, sequence); nullopt on timeout. Forgets the command.
  std::optional<protocol::AckStatus> wait(uint8_t type, uint8_t sequence,
                                          std::chrono::milliseconds timeout);

 private:
  using Key = std::pair<uint8_t, uint8_t>;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<Key, std::optional<protocol::AckStatus>> pending_;
};

}  // namespace boards
}  // namespace robot_driver
