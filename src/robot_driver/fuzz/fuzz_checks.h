#pragma once
// Oracles the fuzz targets check besides "no crash, no sanitizer report": the frames and
// sentences the driver accepts are exactly those the protocol defines as valid, computed
// here independently of the code under test (its own CRC and checksum), and a corrupted
// frame or sentence is never accepted. A violated oracle aborts, so libFuzzer stores the
// input. Each target prints its tally at exit (fuzz.sh long puts it in docs).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/protocol/frame.h"

namespace robot_driver {
namespace fuzz {

inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
  }
}

inline bool finite(double v) { return std::isfinite(v); }

// Counts printed when the run ends: how often each oracle was exercised. "accepted" of a
// corrupted frame or sentence can only be 0, since acceptance aborts the run.
struct Tally {
  const char* target;
  uint64_t inputs = 0;
  uint64_t valid = 0;              // valid frames / sentences / accepted samples seen
  uint64_t invalid_rejected = 0;   // candidates the reference rejects (bad CRC etc.), rejected
  uint64_t corrupted_offered = 0;  // valid ones with one corrupted bit or character
  uint64_t corrupted_accepted = 0;
  explicit Tally(const char* name) : target(name) {}
  ~Tally() {
    std::fprintf(stderr,
                 "fuzz tally %s: inputs %llu, valid %llu, invalid rejected %llu, corrupted "
                 "offered %llu, corrupted accepted %llu\n",
                 target, static_cast<unsigned long long>(inputs),
                 static_cast<unsigned long long>(valid),
                 static_cast<unsigned long long>(invalid_rejected),
                 static_cast<unsigned long long>(corrupted_offered),
                 static_cast<unsigned long long>(corrupted_accepted));
  }
};

// CRC-16/CCITT-FALSE, byte-wise without a table: a second implementation beside
// protocol::crc16 (bitwise), so a bug in one is not hidden by the other.
inline uint16_t referenceCrc16(const uint8_t* data, std::size_t size) {
  uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    uint16_t x = static_cast<uint16_t>(((crc >> 8) ^ data[i]) & 0xFF);
    x = static_cast<uint16_t>(x ^ (x >> 4));
    crc = static_cast<uint16_t>((crc << 8) ^ (x << 12) ^ (x << 5) ^ x);
  }
  return crc;
}

struct FoundFrame {
  std::size_t offset = 0;
  protocol::Frame frame;
};

struct ReferenceScan {
  std::vector<FoundFrame> frames;
  uint64_t rejected = 0;  // sync pairs whose frame was invalid (version, length, CRC)
};

// The frames of a byte stream as doc/board_protocol.md defines them: after a bad frame the
// search resumes at the byte after its first sync byte; an incomplete frame at the end is
// not (yet) a frame.
inline ReferenceScan referenceFrames(const std::vector<uint8_t>& s) {
  ReferenceScan scan;
  std::size_t i = 0;
  while (i + 1 < s.size()) {
    if (s[i] != 0xA5 || s[i + 1] != 0x5A) {
      ++i;
      continue;
    }
    if (s.size() - i < 7) break;
    const std::size_t length = s[i + 6];
    if (s[i + 2] != 1 || length > 64) {
      ++scan.rejected;
      ++i;
      continue;
    }
    const std::size_t total = 7 + length + 2;
    if (s.size() - i < total) break;
    const unsigned received = s[i + total - 2] | (unsigned(s[i + total - 1]) << 8);
    if (referenceCrc16(&s[i + 2], total - 4) != received) {
      ++scan.rejected;
      ++i;
      continue;
    }
    FoundFrame f;
    f.offset = i;
    f.frame.version = s[i + 2];
    f.frame.board = s[i + 3];
    f.frame.type = s[i + 4];
    f.frame.sequence = s[i + 5];
    f.frame.payload.assign(s.begin() + long(i) + 7, s.begin() + long(i + 7 + length));
    scan.frames.push_back(std::move(f));
    i += total;
  }
  return scan;
}

inline bool sameFrame(const protocol::Frame& a, const protocol::Frame& b) {
  return a.version == b.version && a.board == b.board && a.type == b.type &&
         a.sequence == b.sequence && a.payload == b.payload;
}

// Frames of the reference scan that a board's link counts as its own (stats().frames).
inline uint64_t boardFrames(const ReferenceScan& scan, protocol::BoardId board) {
  return static_cast<uint64_t>(
      std::count_if(scan.frames.begin(), scan.frames.end(), [&](const FoundFrame& f) {
        return f.frame.board == static_cast<uint8_t>(board) &&
               !protocol::isHostToBoard(f.frame.type);
      }));
}

// Every decoded frame must re-encode to bytes that decode to the same frame.
inline void checkRoundTrip(const protocol::Frame& f) {
  const std::vector<uint8_t> bytes = protocol::encodeFrame(f);
  int frames = 0;
  protocol::FrameDecoder again(
      [&](const protocol::Frame& g) {
        ++frames;
        require(sameFrame(g, f), "frame round trip");
      },
      [](protocol::FrameError) { require(false, "re-encoded frame rejected"); });
  again.feed(bytes);
  require(frames == 1, "re-encoded frame not found exactly once");
}

// The frames FrameDecoder finds in `stream`, fed in `chunk`-byte pieces.
inline std::vector<protocol::Frame> decodeFrames(const std::vector<uint8_t>& stream,
                                                 std::size_t chunk) {
  std::vector<protocol::Frame> out;
  protocol::FrameDecoder decoder([&](const protocol::Frame& f) { out.push_back(f); },
                                 [](protocol::FrameError) {});
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    decoder.feed(stream.data() + i, std::min(chunk, stream.size() - i));
  }
  return out;
}

// The decoder accepts exactly the reference's frames, in order: no frame with a bad CRC,
// version or length, and no valid frame lost.
inline void checkSameFrames(const std::vector<protocol::Frame>& decoded, const ReferenceScan& scan,
                            Tally& tally) {
  require(decoded.size() == scan.frames.size(), "decoder and reference disagree on frame count");
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    require(sameFrame(decoded[i], scan.frames[i].frame), "decoded frame differs from reference");
    checkRoundTrip(decoded[i]);
  }
  tally.valid += scan.frames.size();
  tally.invalid_rejected += scan.rejected;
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

// The stream feedInChunks feeds.
inline std::vector<uint8_t> streamOf(const uint8_t* data, std::size_t size) {
  return size == 0 ? std::vector<uint8_t>() : std::vector<uint8_t>(data + 1, data + size);
}

// Builds a valid frame of `board` from the input (type, sequence and payload bytes), flips
// one bit of it between the version byte and the CRC, and checks that neither the decoder
// nor a fresh board (make_board() -> object with onBytes and stats()) takes the corrupted
// frame; before corruption the board takes it. CRC-16 detects every single-bit error, so
// the reference itself must reject the frame unless the flip changed its length byte.
template <typename MakeBoard>
void checkCorruptedFrame(const uint8_t* data, std::size_t size, protocol::BoardId board,
                         MakeBoard&& make_board, Tally& tally) {
  if (size < 4) return;
  std::vector<uint8_t> payload(data + 4, data + std::min<std::size_t>(size, 4 + 64));
  // Board-to-host types only (the link drops the others before the board sees them).
  const uint8_t type = static_cast<uint8_t>(data[1] & 0x7F);
  std::vector<uint8_t> bytes = protocol::encodeFrame(board, type, data[2], payload);
  {
    auto good = make_board();
    good.onBytes(bytes.data(), bytes.size(), 1000.0);
    require(good.stats().frames == 1, "board did not count a valid frame");
  }
  const std::size_t at = 2 + data[3] % (bytes.size() - 2);
  bytes[at] = static_cast<uint8_t>(bytes[at] ^ (1u << (data[size - 1] % 8)));
  const ReferenceScan scan = referenceFrames(bytes);
  const bool whole_frame_found = !scan.frames.empty() && scan.frames.front().offset == 0;
  if (at != 6) require(!whole_frame_found, "reference CRC missed a single-bit error");
  ++tally.corrupted_offered;
  if (whole_frame_found) return;  // a new length made other bytes a valid frame: not corrupt
  const std::size_t chunk = 1 + data[0] % 16;
  const std::vector<protocol::Frame> decoded = decodeFrames(bytes, chunk);
  if (decoded.size() != scan.frames.size()) ++tally.corrupted_accepted;
  checkSameFrames(decoded, scan, tally);
  auto corrupted = make_board();
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    corrupted.onBytes(bytes.data() + i, std::min(chunk, bytes.size() - i), 1000.0);
  }
  require(corrupted.stats().frames == boardFrames(scan, board), "board accepted a corrupted frame");
}

// The stream and corruption oracles of a board's fuzz target, after `board` has been fed
// the input by feedInChunks: the decoder and the board took exactly the reference's frames,
// and a corrupted frame reaches neither (checkCorruptedFrame).
template <typename Board, typename MakeBoard>
void checkBoardStream(const uint8_t* data, std::size_t size, const Board& board,
                      protocol::BoardId id, MakeBoard&& make_board, Tally& tally) {
  const std::vector<uint8_t> stream = streamOf(data, size);
  const ReferenceScan scan = referenceFrames(stream);
  checkSameFrames(decodeFrames(stream, size == 0 ? 1 : 1 + data[0] % 64), scan, tally);
  require(board.stats().frames == boardFrames(scan, id),
          "board frames differ from the reference's");
  checkCorruptedFrame(data, size, id, make_board, tally);
}

}  // namespace fuzz
}  // namespace robot_driver
