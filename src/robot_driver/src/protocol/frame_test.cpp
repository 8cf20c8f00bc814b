#include "robot_driver/protocol/frame.h"

#include <gtest/gtest.h>

#include <random>

namespace robot_driver {
namespace protocol {
namespace {

Frame sampleFrame(uint8_t sequence, std::size_t payload_size = 12) {
  Frame f;
  f.board = static_cast<uint8_t>(BoardId::kMotor);
  f.type = 0x01;
  f.sequence = sequence;
  for (std::size_t i = 0; i < payload_size; ++i) f.payload.push_back(static_cast<uint8_t>(i * 7));
  return f;
}

struct Collector {
  std::vector<Frame> frames;
  std::vector<FrameError> errors;
  FrameDecoder decoder{[this](const Frame& f) { frames.push_back(f); },
                       [this](FrameError e) { errors.push_back(e); }};
};

TEST(Frame, ByteExactLayout) {
  Frame f;
  f.board = 0x02;
  f.type = 0x81;
  f.sequence = 0x10;
  f.payload = {0x01, 0x88, 0x13};  // SET_SONAR_MODE circular, 5000 mm
  const std::vector<uint8_t> bytes = encodeFrame(f);
  ASSERT_EQ(bytes.size(), 12u);
  const std::vector<uint8_t> head(bytes.begin(), bytes.begin() + 10);
  EXPECT_EQ(head,
            (std::vector<uint8_t>{0xA5, 0x5A, 0x01, 0x02, 0x81, 0x10, 0x03, 0x01, 0x88, 0x13}));
  // The spec's worked example (doc/board_protocol.md): CRC 0x9F5B, sent low byte first.
  EXPECT_EQ(bytes[10], 0x5B);
  EXPECT_EQ(bytes[11], 0x9F);
}

TEST(Frame, RoundTripInOneChunkAndByteByByte) {
  std::vector<uint8_t> stream;
  for (uint8_t s = 0; s < 5; ++s) {
    const auto b = encodeFrame(sampleFrame(s, s * 3));
    stream.insert(stream.end(), b.begin(), b.end());
  }
  Collector whole;
  whole.decoder.feed(stream);
  Collector bytewise;
  for (uint8_t b : stream) bytewise.decoder.feed(&b, 1);
  for (const Collector* c : {&whole, &bytewise}) {
    ASSERT_EQ(c->frames.size(), 5u);
    EXPECT_TRUE(c->errors.empty());
    for (uint8_t s = 0; s < 5; ++s) {
      EXPECT_EQ(c->frames[s].sequence, s);
      EXPECT_EQ(c->frames[s].payload, sampleFrame(s, s * 3).payload);
    }
  }
}

TEST(Frame, EmptyAndMaximumPayloads) {
  Collector c;
  c.decoder.feed(encodeFrame(sampleFrame(1, 0)));
  c.decoder.feed(encodeFrame(sampleFrame(2, kMaxPayload)));
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_TRUE(c.frames[0].payload.empty());
  EXPECT_EQ(c.frames[1].payload.size(), kMaxPayload);
  Frame too_long = sampleFrame(3, kMaxPayload + 1);
  EXPECT_THROW(encodeFrame(too_long), std::length_error);
}

TEST(Frame, GarbageBetweenFramesIsSkippedAndCounted) {
  Collector c;
  const std::vector<uint8_t> noise = {0x00, 0xFF, 0xA5, 0x00, 0x5A, 0x13};
  c.decoder.feed(noise);
  c.decoder.feed(encodeFrame(sampleFrame(9)));
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].sequence, 9);
  EXPECT_EQ(c.decoder.discardedBytes(), noise.size());
  EXPECT_TRUE(c.errors.empty());
}

TEST(Frame, CorruptedFrameIsRejectedAndTheNextOneSurvives) {
  auto bad = encodeFrame(sampleFrame(1));
  bad[9] ^= 0x40;  // a payload byte
  const auto good = encodeFrame(sampleFrame(2));
  Collector c;
  c.decoder.feed(bad);
  c.decoder.feed(good);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0], FrameError::kBadCrc);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].sequence, 2);
}

TEST(Frame, TruncatedFrameDoesNotSwallowTheFollowingFrame) {
  // A frame cut short (board reset mid-frame): its length claims bytes that belong to the
  // next frame, whose CRC then fails; the decoder must resynchronise inside that span.
  auto cut = encodeFrame(sampleFrame(1, 20));
  cut.resize(10);
  const auto good = encodeFrame(sampleFrame(2));
  Collector c;
  c.decoder.feed(cut);
  c.decoder.feed(good);
  c.decoder.feed(encodeFrame(sampleFrame(3)));
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0].sequence, 2);
  EXPECT_EQ(c.frames[1].sequence, 3);
  EXPECT_EQ(c.errors, std::vector<FrameError>{FrameError::kBadCrc});
}

TEST(Frame, VersionAndLengthErrors) {
  auto v2 = encodeFrame(sampleFrame(1));
  v2[2] = 2;
  auto huge = encodeFrame(sampleFrame(2));
  huge[6] = kMaxPayload + 1;
  Collector c;
  c.decoder.feed(v2);
  c.decoder.feed(huge);
  c.decoder.feed(encodeFrame(sampleFrame(3)));
  EXPECT_EQ(c.errors, (std::vector<FrameError>{FrameError::kUnsupportedVersion,
                                               FrameError::kPayloadTooLong}));
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].sequence, 3);
}

TEST(Frame, RandomNoiseNeverYieldsFramesAndGoodFramesAfterItSurvive) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  Collector c;
  std::vector<uint8_t> noise(20000);
  for (auto& b : noise) b = static_cast<uint8_t>(byte(rng));
  c.decoder.feed(noise);
  // Random bytes pass a 16-bit CRC with probability 2^-16 per candidate; a handful of false
  // syncs exist in 20000 bytes, so accept at most one lucky frame.
  EXPECT_LE(c.frames.size(), 1u);
  const std::size_t before = c.frames.size();
  // The tail of the noise may hold a partial false frame; a valid frame's worth of padding
  // flushes it out before the real frames arrive.
  c.decoder.feed(std::vector<uint8_t>(kMaxFrameSize, 0x00));
  for (uint8_t s = 0; s < 3; ++s) c.decoder.feed(encodeFrame(sampleFrame(s)));
  ASSERT_EQ(c.frames.size(), before + 3);
  EXPECT_EQ(c.frames.back().sequence, 2);
}

}  // namespace
}  // namespace protocol
}  // namespace robot_driver
