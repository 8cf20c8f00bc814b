#pragma once
// Invariants the fuzz targets check besides "no crash, no sanitizer report".

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "robot_driver/protocol/frame.h"

namespace robot_driver {
namespace fuzz {

inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
  }
}

// Every decoded frame must re-encode to bytes that decode to the same frame.
inline void checkRoundTrip(const protocol::Frame& f) {
  const std::vector<uint8_t> bytes = protocol::encodeFrame(f);
  int frames = 0;
  protocol::FrameDecoder again(
      [&](const protocol::Frame& g) {
        ++frames;
        require(g.board == f.board && g.type == f.type && g.sequence == f.sequence &&
                    g.payload == f.payload,
                "frame round trip");
      },
      [](protocol::FrameError) { require(false, "re-encoded frame rejected"); });
  again.feed(bytes);
  require(frames == 1, "re-encoded frame not found exactly once");
}

// The input as a serial stream: chunks of varying size, receive times that advance.
template <typename Feed>
void feedInChunks(const uint8_t* data, std::size_t size, Feed&& feed) {
  if (size == 0) return;
  const std::size_t chunk = 1 + data[0] % 64;
  double t = 1000.0;
  for (std::size_t i = 1; i < size; i += chunk) {
    feed(data + i, std::min(chunk, size - i), t);
    t += 0.01 * (1 + data[i] % 8);
  }
}

inline bool finite(double v) { return std::isfinite(v); }

}  // namespace fuzz
}  // namespace robot_driver
