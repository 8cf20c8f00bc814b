#include "robot_driver/boards/ack_tracker.h"

namespace robot_driver {
namespace boards {

void AckTracker::expect(uint8_t type, uint8_t sequence) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_[{type, sequence}] = std::nullopt;
}

bool AckTracker::resolve(const protocol::Ack& ack) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = pending_.find({ack.command_type, ack.command_sequence});
  if (it == pending_.end() || it->second) return false;
  it->second = ack.status;
  changed_.notify_all();
  return true;
}

std::optional<protocol::AckStatus> AckTracker::wait(uint8_t type, uint8_t sequence,
                                                    std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const Key key{type, sequence};
  changed_.wait_for(lock, timeout, [&] {
    const auto it = pending_.find(key);
    return it == pending_.end() || it->second.has_value();
  });
  std::optional<protocol::AckStatus> status;
  const auto it = pending_.find(key);
  if (it != pending_.end()) {
    status = it->second;
    pending_.erase(it);
  }
  return status;
}

}  // namespace boards
}  // namespace robot_driver
