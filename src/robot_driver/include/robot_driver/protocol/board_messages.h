#pragma once
// Payloads of the board frames (doc/board_protocol.md): one struct per message type, with
// its encoder and a decoder that checks the payload length and value ranges. Fields are
// little-endian; distances in millimetres, speeds in mm/s, board time in microseconds of
// the board's free-running clock (wraps every 2^32 us, about 71.6 min).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "robot_driver/protocol/frame.h"

namespace robot_driver {
namespace protocol {

// Message types (frame byte 4). Bit 7 set: host to board.
namespace msg {
// Any board.
constexpr uint8_t kIdent = 0x00;         // board -> host, answer to kRequestIdent
constexpr uint8_t kAck = 0x7F;           // board -> host, answer to a mode/turret command
constexpr uint8_t kRequestIdent = 0x80;  // host -> board, empty payload
// Motor / encoder board.
constexpr uint8_t kWheelSample = 0x01;     // board -> host
constexpr uint8_t kSetWheelSpeeds = 0x81;  // host -> board
// Sonar board.
constexpr uint8_t kBeltEcho = 0x01;
constexpr uint8_t kTurretEcho = 0x02;
constexpr uint8_t kTurretPosition = 0x03;
constexpr uint8_t kSetSonarMode = 0x81;
constexpr uint8_t kTurretReset = 0x82;
constexpr uint8_t kTurretPoint = 0x83;
// Beacon board.
constexpr uint8_t kBeaconRange = 0x01;
}  // namespace msg

constexpr bool isHostToBoard(uint8_t type) { return (type & 0x80u) != 0; }

// Why a frame with a valid CRC was still rejected.
enum class PayloadError : uint8_t {
  kBadLength,  // payload size does not match the message type
  kBadValue,   // a field is outside its documented range
};
const char* payloadErrorName(PayloadError error);

template <typename T>
struct Decoded {
  std::optional<T> value;
  PayloadError error = PayloadError::kBadLength;
  bool ok() const { return value.has_value(); }
};

// --- any board ---
// Sent at once on request, so its board time also synchronises the clocks.
struct Ident {
  uint8_t firmware_major = 1;
  uint8_t firmware_minor = 0;
  uint32_t time_us = 0;  // board time when the answer was sent
};
enum class AckStatus : uint8_t { kOk = 0, kBadParameter = 1, kUnknownCommand = 2, kBusy = 3 };
struct Ack {
  uint8_t command_type = 0;
  uint8_t command_sequence = 0;
  AckStatus status = AckStatus::kOk;
};
const char* ackStatusName(AckStatus status);

// --- motor / encoder board ---
struct WheelSample {
  uint32_t time_us = 0;
  uint16_t left_count = 0;  // HCTL-2020 counters as latched
  uint16_t right_count = 0;
  int16_t left_speed_mm_s = 0;  // dynamo (tachogenerator) rim speed, forward positive
  int16_t right_speed_mm_s = 0;
};
struct WheelSpeeds {
  int16_t left_mm_s = 0;
  int16_t right_mm_s = 0;
};

// --- sonar board ---
// Indices (transducer, turret, receiver) are the robot description's order; the board
// handlers check them against it (robot.yaml), the decoders only what the frame says.
constexpr std::size_t kMaxTurretReceivers = 8;  // one flag bit each
struct BeltEcho {
  uint32_t time_us = 0;
  uint8_t transducer = 0;  // index into robot.yaml sonar_belt.transducers
  bool echo = false;       // false: nothing within the configured range
  uint16_t range_mm = 0;
};
struct TurretEcho {
  uint32_t time_us = 0;
  uint8_t turret = 0;  // index into robot.yaml turrets.units
  uint16_t step = 0;   // stepper position, 0 .. steps per revolution - 1
  // One entry per receiver of the turret (1..kMaxTurretReceivers), in robot.yaml order;
  // both the same size.
  std::vector<bool> echo;
  std::vector<uint16_t> range_mm;
};
enum class TurretState : uint8_t { kIdle = 0, kMoving = 1 };
struct TurretPosition {
  uint32_t time_us = 0;
  uint8_t turret = 0;
  TurretState state = TurretState::kIdle;
  uint16_t step = 0;
};
enum class BeltPattern : uint8_t { kFrontOnly = 0, kCircular = 1, kAlternating = 2 };
struct SonarMode {
  BeltPattern pattern = BeltPattern::kCircular;
  uint16_t max_range_mm = 5000;
};
struct TurretReset {
  uint8_t turret = 0;
};
struct TurretPoint {
  uint8_t turret = 0;
  uint16_t step = 0;
};

// --- beacon board ---
struct BeaconRange {
  uint32_t time_us = 0;
  uint8_t receiver = 0;  // index into robot.yaml beacon_receivers.units
  uint8_t emitter = 0;
  bool valid = false;
  uint16_t range_mm = 0;
};

std::vector<uint8_t> encode(const Ident& m);
std::vector<uint8_t> encode(const Ack& m);
std::vector<uint8_t> encode(const WheelSample& m);
std::vector<uint8_t> encode(const WheelSpeeds& m);
std::vector<uint8_t> encode(const BeltEcho& m);
std::vector<uint8_t> encode(const TurretEcho& m);
std::vector<uint8_t> encode(const TurretPosition& m);
std::vector<uint8_t> encode(const SonarMode& m);
std::vector<uint8_t> encode(const TurretReset& m);
std::vector<uint8_t> encode(const TurretPoint& m);
std::vector<uint8_t> encode(const BeaconRange& m);

// Decoders validate what the frame alone can tell (length, flags, enum values, turret and
// transducer indices). Limits that depend on the configuration (steps per revolution,
// emitter count) are checked by the board handlers.
Decoded<Ident> decodeIdent(const std::vector<uint8_t>& payload);
Decoded<Ack> decodeAck(const std::vector<uint8_t>& payload);
Decoded<WheelSample> decodeWheelSample(const std::vector<uint8_t>& payload);
Decoded<WheelSpeeds> decodeWheelSpeeds(const std::vector<uint8_t>& payload);
Decoded<BeltEcho> decodeBeltEcho(const std::vector<uint8_t>& payload);
Decoded<TurretEcho> decodeTurretEcho(const std::vector<uint8_t>& payload);
Decoded<TurretPosition> decodeTurretPosition(const std::vector<uint8_t>& payload);
Decoded<SonarMode> decodeSonarMode(const std::vector<uint8_t>& payload);
Decoded<TurretReset> decodeTurretReset(const std::vector<uint8_t>& payload);
Decoded<TurretPoint> decodeTurretPoint(const std::vector<uint8_t>& payload);
Decoded<BeaconRange> decodeBeaconRange(const std::vector<uint8_t>& payload);

}  // namespace protocol
}  // namespace robot_driver
