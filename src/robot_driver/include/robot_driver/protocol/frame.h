#pragma once
// The board frame (doc/board_protocol.md, byte-exact):
//
//   0xA5 0x5A | version | board | type | sequence | length N | payload (N bytes) | CRC16 LE
//
// The CRC (crc16.h) covers version .. payload, i.e. everything but the sync bytes and itself.
// FrameDecoder is a byte-stream state machine: it finds frames in arbitrary chunks of a
// serial stream, rejects bad ones with a reason and resynchronises on the byte after the
// failed frame's first sync byte, so that a good frame hidden inside a bad one is not lost.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace robot_driver {
namespace protocol {

constexpr uint8_t kSync0 = 0xA5;
constexpr uint8_t kSync1 = 0x5A;
constexpr uint8_t kProtocolVersion = 1;
constexpr std::size_t kHeaderSize = 7;  // sync, sync, version, board, type, sequence, length
constexpr std::size_t kCrcSize = 2;
constexpr std::size_t kMaxPayload = 64;
constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kCrcSize;

// Board identifiers (frame byte 3).
enum class BoardId : uint8_t { kMotor = 0x01, kSonar = 0x02, kBeacon = 0x03 };

struct Frame {
  uint8_t version = kProtocolVersion;
  uint8_t board = 0;
  uint8_t type = 0;
  uint8_t sequence = 0;
  std::vector<uint8_t> payload;
};

// Serialises a frame; the payload must not exceed kMaxPayload (throws std::length_error).
std::vector<uint8_t> encodeFrame(const Frame& frame);
std::vector<uint8_t> encodeFrame(BoardId board, uint8_t type, uint8_t sequence,
                                 std::vector<uint8_t> payload);

// Why the decoder dropped bytes that looked like the start of a frame.
enum class FrameError : uint8_t {
  kUnsupportedVersion,  // version byte is not kProtocolVersion
  kPayloadTooLong,      // length byte above kMaxPayload
  kBadCrc,              // CRC mismatch: corrupted bytes, or a false sync
};
const char* frameErrorName(FrameError error);

class FrameDecoder {
 public:
  using FrameHandler = std::function<void(const Frame&)>;
  using ErrorHandler = std::function<void(FrameError)>;

  FrameDecoder(FrameHandler on_frame, ErrorHandler on_error);

  // Feeds any chunk of the byte stream; handlers run synchronously for each frame or error.
  void feed(const uint8_t* data, std::size_t size);
  void feed(const std::vector<uint8_t>& bytes) { feed(bytes.data(), bytes.size()); }

  // Bytes skipped while hunting for a sync pattern (line noise, partial frames at start-up).
  uint64_t discardedBytes() const { return discarded_bytes_; }
  uint64_t frames() const { return frames_; }

 private:
  void parseBuffer();

  FrameHandler on_frame_;
  ErrorHandler on_error_;
  std::vector<uint8_t> buffer_;
  uint64_t discarded_bytes_ = 0;
  uint64_t frames_ = 0;
};

}  // namespace protocol
}  // namespace robot_driver
