#pragma once
// Counts events by reason ("bad CRC", "ignored talker GP", ...) for the diagnostics: every
// rejected frame, sentence or count is one event with its reason.

#include <cstdint>
#include <map>
#include <string>

namespace robot_driver {
namespace diagnostics {

class EventCounter {
 public:
  void add(const std::string& reason, uint64_t n = 1) {
    by_reason_[reason] += n;
    total_ += n;
    last_ = reason;
  }
  uint64_t total() const { return total_; }
  uint64_t count(const std::string& reason) const {
    const auto it = by_reason_.find(reason);
    return it == by_reason_.end() ? 0 : it->second;
  }
  const std::map<std::string, uint64_t>& byReason() const { return by_reason_; }
  const std::string& last() const { return last_; }

 private:
  std::map<std::string, uint64_t> by_reason_;
  uint64_t total_ = 0;
  std::string last_;
};

}  // namespace diagnostics
}  // namespace robot_driver
