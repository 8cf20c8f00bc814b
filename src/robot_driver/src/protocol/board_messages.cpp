#include "robot_driver/protocol/board_messages.h"

#include "robot_driver/protocol/byte_io.h"

#include <stdexcept>

namespace robot_driver {
namespace protocol {
namespace {

template <typename T>
Decoded<T> fail(PayloadError error) {
  Decoded<T> d;
  d.error = error;
  return d;
}

template <typename T>
Decoded<T> accept(const T& value) {
  Decoded<T> d;
  d.value = value;
  return d;
}

// Payload sizes, one per message type.
constexpr std::size_t kIdentSize = 6;
constexpr std::size_t kAckSize = 3;
constexpr std::size_t kWheelSampleSize = 12;
constexpr std::size_t kWheelSpeedsSize = 4;
constexpr std::size_t kBeltEchoSize = 8;
constexpr std::size_t kTurretEchoHeaderSize = 8;  // + 2 bytes per receiver
constexpr std::size_t kTurretPositionSize = 8;
constexpr std::size_t kSonarModeSize = 3;
constexpr std::size_t kTurretResetSize = 1;
constexpr std::size_t kTurretPointSize = 3;
constexpr std::size_t kBeaconRangeSize = 9;

}  // namespace

const char* payloadErrorName(PayloadError error) {
  switch (error) {
    case PayloadError::kBadLength:
      return "bad payload length";
    case PayloadError::kBadValue:
      return "field out of range";
  }
  return "unknown payload error";
}

const char* ackStatusName(AckStatus status) {
  switch (status) {
    case AckStatus::kOk:
      return "ok";
    case AckStatus::kBadParameter:
      return "bad parameter";
    case AckStatus::kUnknownCommand:
      return "unknown command";
    case AckStatus::kBusy:
      return "busy";
  }
  return "unknown status";
}

std::vector<uint8_t> encode(const Ident& m) {
  ByteWriter w;
  w.u8(m.firmware_major);
  w.u8(m.firmware_minor);
  w.u32(m.time_us);
  return w.take();
}

std::vector<uint8_t> encode(const Ack& m) {
  ByteWriter w;
  w.u8(m.command_type);
  w.u8(m.command_sequence);
  w.u8(static_cast<uint8_t>(m.status));
  return w.take();
}

std::vector<uint8_t> encode(const WheelSample& m) {
  ByteWriter w;
  w.u32(m.time_us);
  w.u16(m.left_count);
  w.u16(m.right_count);
  w.i16(m.left_speed_mm_s);
  w.i16(m.right_speed_mm_s);
  return w.take();
}

std::vector<uint8_t> encode(const WheelSpeeds& m) {
  ByteWriter w;
  w.i16(m.left_mm_s);
  w.i16(m.right_mm_s);
  return w.take();
}

std::vector<uint8_t> encode(const BeltEcho& m) {
  ByteWriter w;
  w.u32(m.time_us);
  w.u8(m.transducer);
  w.u8(m.echo ? 1 : 0);
  w.u16(m.range_mm);
  return w.take();
}

std::vector<uint8_t> encode(const TurretEcho& m) {
  ByteWriter w;
  w.u32(m.time_us);
  w.u8(m.turret);
  if (m.echo.empty() || m.echo.size() > kMaxTurretReceivers || m.echo.size() != m.range_mm.size()) {
    throw std::invalid_argument("TURRET_ECHO needs 1-8 receivers, as many echo flags as ranges");
  }
  uint8_t flags = 0;
  for (std::size_t i = 0; i < m.echo.size(); ++i) flags |= static_cast<uint8_t>(m.echo[i] << i);
  w.u8(flags);
  w.u16(m.step);
  for (uint16_t r : m.range_mm) w.u16(r);
  return w.take();
}

std::vector<uint8_t> encode(const TurretPosition& m) {
  ByteWriter w;
  w.u32(m.time_us);
  w.u8(m.turret);
  w.u8(static_cast<uint8_t>(m.state));
  w.u16(m.step);
  return w.take();
}

std::vector<uint8_t> encode(const SonarMode& m) {
  ByteWriter w;
  w.u8(static_cast<uint8_t>(m.pattern));
  w.u16(m.max_range_mm);
  return w.take();
}

std::vector<uint8_t> encode(const TurretReset& m) {
  ByteWriter w;
  w.u8(m.turret);
  return w.take();
}

std::vector<uint8_t> encode(const TurretPoint& m) {
  ByteWriter w;
  w.u8(m.turret);
  w.u16(m.step);
  return w.take();
}

std::vector<uint8_t> encode(const BeaconRange& m) {
  ByteWriter w;
  w.u32(m.time_us);
  w.u8(m.receiver);
  w.u8(m.emitter);
  w.u8(m.valid ? 1 : 0);
  w.u16(m.range_mm);
  return w.take();
}

Decoded<Ident> decodeIdent(const std::vector<uint8_t>& payload) {
  if (payload.size() != kIdentSize) return fail<Ident>(PayloadError::kBadLength);
  ByteReader r(payload);
  Ident m;
  m.firmware_major = r.u8();
  m.firmware_minor = r.u8();
  m.time_us = r.u32();
  return accept(m);
}

Decoded<Ack> decodeAck(const std::vector<uint8_t>& payload) {
  if (payload.size() != kAckSize) return fail<Ack>(PayloadError::kBadLength);
  ByteReader r(payload);
  Ack m;
  m.command_type = r.u8();
  m.command_sequence = r.u8();
  const uint8_t status = r.u8();
  if (status > static_cast<uint8_t>(AckStatus::kBusy)) return fail<Ack>(PayloadError::kBadValue);
  m.status = static_cast<AckStatus>(status);
  return accept(m);
}

Decoded<WheelSample> decodeWheelSample(const std::vector<uint8_t>& payload) {
  if (payload.size() != kWheelSampleSize) return fail<WheelSample>(PayloadError::kBadLength);
  ByteReader r(payload);
  WheelSample m;
  m.time_us = r.u32();
  m.left_count = r.u16();
  m.right_count = r.u16();
  m.left_speed_mm_s = r.i16();
  m.right_speed_mm_s = r.i16();
  return accept(m);
}

Decoded<WheelSpeeds> decodeWheelSpeeds(const std::vector<uint8_t>& payload) {
  if (payload.size() != kWheelSpeedsSize) return fail<WheelSpeeds>(PayloadError::kBadLength);
  ByteReader r(payload);
  WheelSpeeds m;
  m.left_mm_s = r.i16();
  m.right_mm_s = r.i16();
  return accept(m);
}

Decoded<BeltEcho> decodeBeltEcho(const std::vector<uint8_t>& payload) {
  if (payload.size() != kBeltEchoSize) return fail<BeltEcho>(PayloadError::kBadLength);
  ByteReader r(payload);
  BeltEcho m;
  m.time_us = r.u32();
  m.transducer = r.u8();
  const uint8_t flags = r.u8();
  m.range_mm = r.u16();
  if (flags > 1) return fail<BeltEcho>(PayloadError::kBadValue);
  m.echo = flags == 1;
  return accept(m);
}

Decoded<TurretEcho> decodeTurretEcho(const std::vector<uint8_t>& payload) {
  // 8 header bytes, then one u16 range per receiver.
  const std::size_t n =
      payload.size() < kTurretEchoHeaderSize ? 0 : (payload.size() - kTurretEchoHeaderSize) / 2;
  if (n < 1 || n > kMaxTurretReceivers || payload.size() != kTurretEchoHeaderSize + 2 * n) {
    return fail<TurretEcho>(PayloadError::kBadLength);
  }
  ByteReader r(payload);
  TurretEcho m;
  m.time_us = r.u32();
  m.turret = r.u8();
  const unsigned flags = r.u8();
  m.step = r.u16();
  m.range_mm.resize(n);
  for (auto& range : m.range_mm) range = r.u16();
  if ((flags >> n) != 0) return fail<TurretEcho>(PayloadError::kBadValue);
  for (std::size_t i = 0; i < n; ++i) m.echo.push_back(((flags >> i) & 1u) != 0);
  return accept(m);
}

Decoded<TurretPosition> decodeTurretPosition(const std::vector<uint8_t>& payload) {
  if (payload.size() != kTurretPositionSize) return fail<TurretPosition>(PayloadError::kBadLength);
  ByteReader r(payload);
  TurretPosition m;
  m.time_us = r.u32();
  m.turret = r.u8();
  const uint8_t state = r.u8();
  m.step = r.u16();
  if (state > static_cast<uint8_t>(TurretState::kMoving)) {
    return fail<TurretPosition>(PayloadError::kBadValue);
  }
  m.state = static_cast<TurretState>(state);
  return accept(m);
}

Decoded<SonarMode> decodeSonarMode(const std::vector<uint8_t>& payload) {
  if (payload.size() != kSonarModeSize) return fail<SonarMode>(PayloadError::kBadLength);
  ByteReader r(payload);
  SonarMode m;
  const uint8_t pattern = r.u8();
  m.max_range_mm = r.u16();
  if (pattern > static_cast<uint8_t>(BeltPattern::kAlternating)) {
    return fail<SonarMode>(PayloadError::kBadValue);
  }
  m.pattern = static_cast<BeltPattern>(pattern);
  return accept(m);
}

Decoded<TurretReset> decodeTurretReset(const std::vector<uint8_t>& payload) {
  if (payload.size() != kTurretResetSize) return fail<TurretReset>(PayloadError::kBadLength);
  TurretReset m;
  m.turret = payload[0];
  return accept(m);
}

Decoded<TurretPoint> decodeTurretPoint(const std::vector<uint8_t>& payload) {
  if (payload.size() != kTurretPointSize) return fail<TurretPoint>(PayloadError::kBadLength);
  ByteReader r(payload);
  TurretPoint m;
  m.turret = r.u8();
  m.step = r.u16();
  return accept(m);
}

Decoded<BeaconRange> decodeBeaconRange(const std::vector<uint8_t>& payload) {
  if (payload.size() != kBeaconRangeSize) return fail<BeaconRange>(PayloadError::kBadLength);
  ByteReader r(payload);
  BeaconRange m;
  m.time_us = r.u32();
  m.receiver = r.u8();
  m.emitter = r.u8();
  const uint8_t flags = r.u8();
  m.range_mm = r.u16();
  if (flags > 1) return fail<BeaconRange>(PayloadError::kBadValue);
  m.valid = flags == 1;
  return accept(m);
}

}  // namespace protocol
}  // namespace robot_driver
