#include "robot_driver/protocol/frame.h"

#include <algorithm>
#include <stdexcept>

#include "robot_driver/protocol/crc16.h"

namespace robot_driver {
namespace protocol {

std::vector<uint8_t> encodeFrame(const Frame& frame) {
  if (frame.payload.size() > kMaxPayload) {
    throw std::length_error("board frame payload of " + std::to_string(frame.payload.size()) +
                            " bytes exceeds " + std::to_string(kMaxPayload));
  }
  std::vector<uint8_t> out;
  out.reserve(kHeaderSize + frame.payload.size() + kCrcSize);
  out.push_back(kSync0);
  out.push_back(kSync1);
  out.push_back(frame.version);
  out.push_back(frame.board);
  out.push_back(frame.type);
  out.push_back(frame.sequence);
  out.push_back(static_cast<uint8_t>(frame.payload.size()));
  out.insert(out.end(), frame.payload.begin(), frame.payload.end());
  const uint16_t crc = crc16(out.data() + 2, out.size() - 2);
  out.push_back(static_cast<uint8_t>(crc & 0xFF));
  out.push_back(static_cast<uint8_t>(crc >> 8));
  return out;
}

std::vector<uint8_t> encodeFrame(BoardId board, uint8_t type, uint8_t sequence,
                                 std::vector<uint8_t> payload) {
  Frame f;
  f.board = static_cast<uint8_t>(board);
  f.type = type;
  f.sequence = sequence;
  f.payload = std::move(payload);
  return encodeFrame(f);
}

const char* frameErrorName(FrameError error) {
  switch (error) {
    case FrameError::kUnsupportedVersion:
      return "unsupported protocol version";
    case FrameError::kPayloadTooLong:
      return "payload length too long";
    case FrameError::kBadCrc:
      return "bad CRC";
  }
  return "unknown frame error";
}

FrameDecoder::FrameDecoder(FrameHandler on_frame, ErrorHandler on_error)
    : on_frame_(std::move(on_frame)), on_error_(std::move(on_error)) {
  buffer_.reserve(2 * kMaxFrameSize);
}

void FrameDecoder::feed(const uint8_t* data, std::size_t size) {
  // Bounded work per byte: the buffer never holds more than one frame plus one chunk, and
  // parseBuffer consumes everything it can before returning.
  for (std::size_t i = 0; i < size;) {
    const std::size_t take = std::min(size - i, kMaxFrameSize);
    buffer_.insert(buffer_.end(), data + i, data + i + take);
    i += take;
    parseBuffer();
  }
}

void FrameDecoder::parseBuffer() {
  std::size_t start = 0;
  const auto drop = [&](std::size_t count) {
    start += count;
    discarded_bytes_ += count;
  };
  while (true) {
    // Hunt for the two sync bytes.
    while (start < buffer_.size() && buffer_[start] != kSync0) drop(1);
    if (buffer_.size() - start < 2) break;
    if (buffer_[start + 1] != kSync1) {
      drop(1);
      continue;
    }
    if (buffer_.size() - start < kHeaderSize) break;
    const uint8_t version = buffer_[start + 2];
    const std::size_t length = buffer_[start + 6];
    if (version != kProtocolVersion) {
      on_error_(FrameError::kUnsupportedVersion);
      drop(1);
      continue;
    }
    if (length > kMaxPayload) {
      on_error_(FrameError::kPayloadTooLong);
      drop(1);
      continue;
    }
    const std::size_t total = kHeaderSize + length + kCrcSize;
    if (buffer_.size() - start < total) break;
    const uint8_t* f = buffer_.data() + start;
    const uint16_t received = static_cast<uint16_t>(f[total - 2] | (f[total - 1] << 8));
    if (crc16(f + 2, total - 4) != received) {
      on_error_(FrameError::kBadCrc);
      drop(1);
      continue;
    }
    Frame frame;
    frame.version = version;
    frame.board = f[3];
    frame.type = f[4];
    frame.sequence = f[5];
    frame.payload.assign(f + kHeaderSize, f + kHeaderSize + length);
    start += total;
    ++frames_;
    on_frame_(frame);
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
}

}  // namespace protocol
}  // namespace robot_driver
