#pragma once
// A sender's name (the logical sensor's node name, e.g. "/robot/fusion/imu") held in a fixed
// buffer, so that contributions can be copied and queued without heap allocation.

#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <string_view>

namespace fusion_core {
namespace state {

class PeerName {
 public:
  static constexpr std::size_t kCapacity = 63;  // longer names are rejected (valid() false)

  PeerName() = default;
  PeerName(std::string_view name) { assign(name); }  // NOLINT: implicit from text is intended
  PeerName(const char* name) : PeerName(std::string_view(name)) {}
  PeerName(const std::string& name) : PeerName(std::string_view(name)) {}

  // False (and the name left empty) if name is longer than kCapacity.
  bool assign(std::string_view name) {
    if (name.size() > kCapacity) {
      size_ = 0;
      too_long_ = true;
      return false;
    }
    std::copy(name.begin(), name.end(), data_.begin());
    size_ = static_cast<std::uint8_t>(name.size());
    too_long_ = false;
    return true;
  }

  std::string_view view() const { return std::string_view(data_.data(), size_); }
  std::string str() const { return std::string(view()); }
  bool empty() const { return size_ == 0; }
  // False when the assigned name did not fit.
  bool valid() const { return !too_long_; }

  friend bool operator==(const PeerName& a, const PeerName& b) { return a.view() == b.view(); }
  friend bool operator!=(const PeerName& a, const PeerName& b) { return !(a == b); }
  friend bool operator<(const PeerName& a, const PeerName& b) { return a.view() < b.view(); }

 private:
  std::array<char, kCapacity> data_{};
  std::uint8_t size_ = 0;
  bool too_long_ = false;
};

}  // namespace state
}  // namespace fusion_core
