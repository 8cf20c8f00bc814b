#include "robot_driver/protocol/board_messages.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace robot_driver {
namespace protocol {
namespace {

TEST(BoardMessages, WheelSampleIsLittleEndianAndRoundTrips) {
  WheelSample m;
  m.time_us = 0x01020304;
  m.left_count = 0xFFFE;
  m.right_count = 0x0102;
  m.left_speed_mm_s = -1000;
  m.right_speed_mm_s = 1000;
  const auto bytes = encode(m);
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0x04, 0x03, 0x02, 0x01, 0xFE, 0xFF, 0x02, 0x01, 0x18, 0xFC,
                                         0xE8, 0x03}));
  const auto d = decodeWheelSample(bytes);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value->time_us, m.time_us);
  EXPECT_EQ(d.value->left_count, m.left_count);
  EXPECT_EQ(d.value->right_count, m.right_count);
  EXPECT_EQ(d.value->left_speed_mm_s, -1000);
  EXPECT_EQ(d.value->right_speed_mm_s, 1000);
}

TEST(BoardMessages, EveryDecoderRejectsWrongLengths) {
  const std::vector<uint8_t> one = {0};
  const std::vector<uint8_t> many(21, 0);  // odd: no TURRET_ECHO receiver count fits
  for (const auto& p : {one, many}) {
    EXPECT_FALSE(decodeIdent(p).ok());
    EXPECT_FALSE(decodeAck(p).ok());
    EXPECT_FALSE(decodeWheelSample(p).ok());
    EXPECT_FALSE(decodeWheelSpeeds(p).ok());
    EXPECT_FALSE(decodeBeltEcho(p).ok());
    EXPECT_FALSE(decodeTurretEcho(p).ok());
    EXPECT_FALSE(decodeTurretPosition(p).ok());
    EXPECT_FALSE(decodeSonarMode(p).ok());
    EXPECT_FALSE(decodeTurretPoint(p).ok());
    EXPECT_FALSE(decodeBeaconRange(p).ok());
    EXPECT_EQ(decodeBeaconRange(p).error, PayloadError::kBadLength);
  }
  EXPECT_FALSE(decodeTurretReset(many).ok());
}

TEST(BoardMessages, SonarMessagesRoundTrip) {
  TurretEcho t;
  t.time_us = 123456;
  t.turret = 1;
  t.step = 119;
  t.echo = {true, false, true};
  t.range_mm = {1200, 0, 4999};
  const auto dt = decodeTurretEcho(encode(t));
  ASSERT_TRUE(dt.ok());
  EXPECT_EQ(dt.value->step, 119);
  EXPECT_EQ(dt.value->echo, t.echo);
  EXPECT_EQ(dt.value->range_mm, t.range_mm);

  BeltEcho b;
  b.transducer = 11;
  b.echo = true;
  b.range_mm = 300;
  const auto db = decodeBeltEcho(encode(b));
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(db.value->transducer, 11);
  EXPECT_TRUE(db.value->echo);

  SonarMode mode;
  mode.pattern = BeltPattern::kAlternating;
  mode.max_range_mm = 2500;
  const auto dm = decodeSonarMode(encode(mode));
  ASSERT_TRUE(dm.ok());
  EXPECT_EQ(dm.value->pattern, BeltPattern::kAlternating);
  EXPECT_EQ(dm.value->max_range_mm, 2500);
}

TEST(BoardMessages, TurretEchoesHaveOneRangePerReceiver) {
  TurretEcho t;
  t.turret = 4;  // the decoder takes any index; the board checks it against robot.yaml
  t.echo = {false, true};
  t.range_mm = {0, 700};
  const auto two = encode(t);
  EXPECT_EQ(two.size(), 8u + 2u * 2u);
  const auto d = decodeTurretEcho(two);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value->turret, 4);
  EXPECT_EQ(d.value->echo, t.echo);
  EXPECT_EQ(d.value->range_mm, t.range_mm);
  auto flags = two;
  flags[5] = 4;  // an echo at a third receiver of a two-receiver frame
  EXPECT_EQ(decodeTurretEcho(flags).error, PayloadError::kBadValue);
  EXPECT_EQ(decodeTurretEcho(std::vector<uint8_t>(8, 0)).error, PayloadError::kBadLength);
  EXPECT_EQ(decodeTurretEcho(std::vector<uint8_t>(8 + 2 * 9, 0)).error, PayloadError::kBadLength);
  t.echo.assign(9, true);
  t.range_mm.assign(9, 1);
  EXPECT_THROW(encode(t), std::invalid_argument);
  t.echo.assign(2, true);
  EXPECT_THROW(encode(t), std::invalid_argument);  // 2 flags, 9 ranges
}

TEST(BoardMessages, OutOfRangeFieldsAreRejected) {
  BeltEcho b;
  b.transducer = 200;  // any index: the board checks it against robot.yaml
  EXPECT_TRUE(decodeBeltEcho(encode(b)).ok());
  auto flags = encode(BeltEcho{});
  flags[5] = 2;  // reserved flag bit
  EXPECT_EQ(decodeBeltEcho(flags).error, PayloadError::kBadValue);
  auto mode = encode(SonarMode{});
  mode[0] = 3;
  EXPECT_EQ(decodeSonarMode(mode).error, PayloadError::kBadValue);
  auto beacon = encode(BeaconRange{});
  beacon[6] = 2;  // reserved flag bit
  EXPECT_EQ(decodeBeaconRange(beacon).error, PayloadError::kBadValue);
  auto ack = encode(Ack{});
  ack[2] = 9;
  EXPECT_EQ(decodeAck(ack).error, PayloadError::kBadValue);
}

TEST(BoardMessages, BeaconAndCommandsRoundTrip) {
  BeaconRange r;
  r.time_us = 0xFFFFFFFF;
  r.receiver = 1;
  r.emitter = 1;
  r.valid = true;
  r.range_mm = 9876;
  const auto d = decodeBeaconRange(encode(r));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value->time_us, 0xFFFFFFFFu);
  EXPECT_EQ(d.value->range_mm, 9876);
  EXPECT_TRUE(d.value->valid);

  const auto p = decodeTurretPoint(encode(TurretPoint{1, 60}));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.value->turret, 1);
  EXPECT_EQ(p.value->step, 60);
  const auto s = decodeWheelSpeeds(encode(WheelSpeeds{-250, 32767}));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value->left_mm_s, -250);
  EXPECT_EQ(s.value->right_mm_s, 32767);
}

std::string hex(const std::vector<uint8_t>& bytes) {
  std::string out;
  char byte[4];
  for (uint8_t b : bytes) {
    std::snprintf(byte, sizeof(byte), out.empty() ? "%02X" : " %02X", b);
    out += byte;
  }
  return out;
}

const auto frame = [](BoardId board, uint8_t type, uint8_t sequence, std::vector<uint8_t> payload) {
  return encodeFrame(board, type, sequence, std::move(payload));
};

// The worked examples of doc/board_protocol.md, byte for byte.
TEST(BoardMessages, SpecWorkedExamples) {
  WheelSample w;
  w.time_us = 1000000;
  w.left_count = 65535;
  w.right_count = 3;
  w.left_speed_mm_s = 250;
  w.right_speed_mm_s = -125;
  EXPECT_EQ(hex(frame(BoardId::kMotor, msg::kWheelSample, 0x2A, encode(w))),
            "A5 5A 01 01 01 2A 0C 40 42 0F 00 FF FF 03 00 FA 00 83 FF D3 68");
  EXPECT_EQ(hex(frame(BoardId::kMotor, msg::kSetWheelSpeeds, 7, encode(WheelSpeeds{200, 600}))),
            "A5 5A 01 01 81 07 04 C8 00 58 02 6E 77");
  EXPECT_EQ(hex(frame(BoardId::kSonar, msg::kSetSonarMode, 0x10,
                      encode(SonarMode{BeltPattern::kCircular, 5000}))),
            "A5 5A 01 02 81 10 03 01 88 13 5B 9F");
  EXPECT_EQ(hex(frame(BoardId::kSonar, msg::kTurretPoint, 0x11, encode(TurretPoint{0, 33}))),
            "A5 5A 01 02 83 11 03 00 21 00 CE 0C");
  EXPECT_EQ(hex(frame(BoardId::kSonar, msg::kAck, 5,
                      encode(Ack{msg::kTurretPoint, 0x11, AckStatus::kOk}))),
            "A5 5A 01 02 7F 05 03 83 11 00 52 7C");
  BeaconRange r;
  r.time_us = 2500000;
  r.receiver = 1;
  r.emitter = 0;
  r.valid = true;
  r.range_mm = 7250;
  EXPECT_EQ(hex(frame(BoardId::kBeacon, msg::kBeaconRange, 0, encode(r))),
            "A5 5A 01 03 01 00 09 A0 25 26 00 01 00 01 52 1C 9F F9");
  EXPECT_EQ(hex(frame(BoardId::kBeacon, msg::kRequestIdent, 0, {})), "A5 5A 01 03 80 00 00 DB 1B");
  EXPECT_EQ(hex(frame(BoardId::kBeacon, msg::kIdent, 1, encode(Ident{1, 0, 2600000}))),
            "A5 5A 01 03 00 01 06 01 00 40 AC 27 00 CF 27");
}

}  // namespace
}  // namespace protocol
}  // namespace robot_driver
