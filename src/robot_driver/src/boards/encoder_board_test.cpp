#include "robot_driver/boards/encoder_board.h"

#include <gtest/gtest.h>

#include <cmath>

#include "board_test_util.h"

namespace robot_driver {
namespace boards {
namespace {

namespace p = protocol;
using testing::feed;
using testing::frameBytes;

EncoderBoardConfig thesisRobot() {
  EncoderBoardConfig c;
  c.counts_per_revolution = 2000;
  c.wheel_radius = 0.1;
  c.track = 0.5;
  c.limits.counts_per_metre = 2000 / (2 * M_PI * 0.1);
  c.limits.max_speed = 1.0;
  return c;
}

struct Recorder {
  std::vector<WheelState> wheels;
  std::vector<OdometryStep> odometry;
  EncoderBoard::Outputs outputs() {
    return {[this](const WheelState& w) { wheels.push_back(w); },
            [this](const OdometryStep& o) { odometry.push_back(o); }};
  }
};

std::vector<uint8_t> sample(uint8_t seq, double t, double left_counts, double right_counts,
                            double vl, double vr) {
  p::WheelSample s;
  s.time_us = static_cast<uint32_t>(std::llround(t * 1e6));
  s.left_count = static_cast<uint16_t>(static_cast<int64_t>(std::llround(left_counts)));
  s.right_count = static_cast<uint16_t>(static_cast<int64_t>(std::llround(right_counts)));
  s.left_speed_mm_s = static_cast<int16_t>(std::lround(vl * 1000));
  s.right_speed_mm_s = static_cast<int16_t>(std::lround(vr * 1000));
  return frameBytes(p::BoardId::kMotor, p::msg::kWheelSample, seq, p::encode(s));
}

TEST(EncoderBoard, DrivesAnArcAndIntegratesTheOdometry) {
  Recorder rec;
  const EncoderBoardConfig c = thesisRobot();
  EncoderBoard board(c, rec.outputs());
  const double cpm = c.limits.counts_per_metre;
  const double vl = 0.4, vr = 0.6;  // an arc to the left, radius 1.25 m
  for (int i = 0; i <= 200; ++i) {  // 10 s at 20 Hz
    const double t = i * 0.05;
    feed(board, sample(static_cast<uint8_t>(i), t, vl * t * cpm, vr * t * cpm, vl, vr),
         100.0 + t + 0.003);
  }
  ASSERT_EQ(rec.wheels.size(), 201u);
  ASSERT_EQ(rec.odometry.size(), 200u);
  // After 10 s the centre travelled 5 m along a 1.25 m radius circle: 4 rad.
  const auto& pose = rec.odometry.back().pose;
  EXPECT_NEAR(pose.yaw, std::remainder(4.0, 2 * M_PI), 2e-3);
  EXPECT_NEAR(pose.x, 1.25 * std::sin(4.0), 5e-3);
  EXPECT_NEAR(pose.y, 1.25 * (1 - std::cos(4.0)), 5e-3);
  EXPECT_NEAR(rec.odometry.back().linear, 0.5, 1e-9);
  EXPECT_NEAR(rec.odometry.back().angular, 0.4, 1e-9);
  // Board time (0 at start) was mapped onto the host clock (100 s later).
  EXPECT_NEAR(rec.wheels.back().stamp, 110.0, 0.004);
  EXPECT_NEAR(rec.odometry.back().stamp - rec.odometry.back().start, 0.05, 1e-6);
  EXPECT_NEAR(rec.wheels.back().left_angle, vl * 10.0 / 0.1, 2 * M_PI / 2000);
  EXPECT_GT(rec.odometry.back().pose.covariance[0], 0.0);
  EXPECT_EQ(board.stats().rejected.total(), 0u);
  EXPECT_EQ(board.stats().lost_frames, 0u);
}

TEST(EncoderBoard, GlitchesCorruptionAndLostFramesAreCountedWithTheirReason) {
  Recorder rec;
  EncoderBoard board(thesisRobot(), rec.outputs());
  feed(board, sample(0, 0.00, 1000, 1000, 0.5, 0.5), 1.0);
  feed(board, sample(1, 0.05, 1080, 1080, 0.5, 0.5), 1.05);
  feed(board, sample(2, 0.10, 1160 + 256, 1160, 0.5, 0.5), 1.10);  // left byte-read glitch
  auto corrupt = sample(3, 0.15, 1240, 1240, 0.5, 0.5);
  corrupt[9] ^= 0x10;
  feed(board, corrupt, 1.15);
  feed(board, sample(5, 0.25, 1400, 1400, 0.5, 0.5), 1.25);  // 4 lost
  feed(board, frameBytes(p::BoardId::kSonar, p::msg::kBeltEcho, 6, {}), 1.3);
  feed(board, frameBytes(p::BoardId::kMotor, 0x42, 7, {}), 1.3);
  feed(board, frameBytes(p::BoardId::kMotor, p::msg::kWheelSample, 8, {1, 2, 3}), 1.3);

  const LinkStats s = board.stats();
  EXPECT_EQ(s.rejected.count("counter glitch (left wheel)"), 1u);
  EXPECT_EQ(s.rejected.count("bad CRC"), 1u);
  EXPECT_EQ(s.rejected.count("frame from another board (id 2)"), 1u);
  EXPECT_EQ(s.rejected.count("unknown message type 66"), 1u);
  EXPECT_EQ(s.rejected.count("WHEEL_SAMPLE: bad payload length"), 1u);
  EXPECT_EQ(s.rejected.total(), 5u);
  EXPECT_EQ(s.lost_frames, 3u);  // 3 (corrupt), 4, and 6 (another board's frame)
  ASSERT_EQ(rec.wheels.size(), 3u);
  EXPECT_EQ(rec.wheels.back().left, 400);  // the glitch did not leak into the counts
  EXPECT_EQ(rec.wheels.back().glitches, 1u);
  ASSERT_EQ(rec.odometry.size(), 2u);
  EXPECT_NEAR(rec.odometry.back().increment.distance,
              320 / board.tracker().limits().counts_per_metre, 1e-12);
}

// Drives straight at `v` for `samples` readings at 20 Hz from board time t0 and counts c0.
void driveStraight(EncoderBoard& board, uint8_t& seq, double& t, double& counts, double v,
                   int samples) {
  const double cpm = thesisRobot().limits.counts_per_metre;
  for (int i = 0; i < samples; ++i) {
    feed(board, sample(seq++, t, counts, counts, v, v), 100.0 + t);
    t += 0.05;
    counts += v * 0.05 * cpm;
  }
}

TEST(EncoderBoard, AGapIsReportedAndItsIncrementCarriesACovarianceCoveringAnyMotion) {
  Recorder rec;
  const EncoderBoardConfig c = thesisRobot();
  EncoderBoard board(c, rec.outputs());
  uint8_t seq = 0;
  double t = 0.0, counts = 1000.0;
  const double v = 0.5;
  driveStraight(board, seq, t, counts, v, 21);
  const int64_t before = rec.wheels.back().left;
  const std::size_t steps = rec.odometry.size();
  const double normal_variance = rec.odometry.back().increment.covariance[0];
  // The link stalls for 10 s (longer than the 6.86 s of unambiguous travel); the robot
  // kept driving at 0.5 m/s.
  const double gap = 10.0;
  t += gap - 0.05;
  counts += v * (gap - 0.05) * c.limits.counts_per_metre;
  driveStraight(board, seq, t, counts, v, 1);
  EXPECT_EQ(board.tracker().gaps(), 1u);
  EXPECT_EQ(board.tracker().glitches(), 0u);
  EXPECT_EQ(board.stats().rejected.count(
                "gap beyond the counters' unambiguous travel, counters re-anchored"),
            1u);
  EXPECT_EQ(rec.wheels.back().left, before);  // the counts invent nothing
  ASSERT_EQ(rec.odometry.size(), steps + 1);
  const OdometryStep& o = rec.odometry.back();
  EXPECT_NEAR(o.stamp - o.start, gap, 1e-3);
  EXPECT_NEAR(o.increment.dx, v * gap, 1e-5);  // the dynamos' estimate
  // Each wheel: uniform over +-1.5 m/s x 10 s, variance 75 m^2; dx is their mean.
  const double reach = c.limits.max_speed * c.limits.speed_margin * gap;
  EXPECT_GT(o.increment.covariance[0], 0.5 * reach * reach / 3.0);
  EXPECT_GT(o.increment.covariance[8], 2.0 * reach * reach / 3.0 / (c.track * c.track));
  EXPECT_GT(o.increment.covariance[0], 1e5 * normal_variance);
  // The next reading continues normally from the re-anchored counters.
  driveStraight(board, seq, t, counts, v, 1);
  ASSERT_EQ(rec.odometry.size(), steps + 2);
  EXPECT_NEAR(rec.odometry.back().increment.dx, v * 0.05, 1e-3);
  EXPECT_LT(rec.odometry.back().increment.covariance[0], 10 * normal_variance);
}

TEST(EncoderBoard, AGapWithoutTrustedDynamosReportsNoMotionAndTheSameCovariance) {
  Recorder rec;
  EncoderBoardConfig c = thesisRobot();
  c.limits.dynamo_check = false;
  EncoderBoard board(c, rec.outputs());
  uint8_t seq = 0;
  double t = 0.0, counts = 0.0;
  driveStraight(board, seq, t, counts, 0.5, 2);
  t += 8.0;
  driveStraight(board, seq, t, counts, 0.5, 1);
  ASSERT_EQ(board.tracker().gaps(), 1u);
  const OdometryStep& o = rec.odometry.back();
  EXPECT_EQ(o.increment.dx, 0.0);
  EXPECT_EQ(o.increment.dtheta, 0.0);
  // Zero distance: only the reach term (the test robot has no quantisation noise).
  EXPECT_NEAR(o.increment.covariance[0], 0.5 * std::pow(1.5 * 8.05, 2) / 3.0, 1e-4);
}

TEST(EncoderBoard, AReconnectResetsTheCountersWithoutGlitchOrMotion) {
  Recorder rec;
  EncoderBoard board(thesisRobot(), rec.outputs());
  uint8_t seq = 0;
  double t = 0.0, counts = 500.0;
  driveStraight(board, seq, t, counts, 0.3, 10);
  const int64_t before = rec.wheels.back().left;
  const std::size_t steps = rec.odometry.size();
  const auto pose = rec.odometry.back().pose;
  // The link drops; the board restarts with its counters at 0 and the robot elsewhere.
  board.resetCounters();
  EXPECT_EQ(board.counterResets(), 1u);
  t += 3.0;
  counts = 40000.0;
  driveStraight(board, seq, t, counts, 0.3, 1);
  EXPECT_EQ(rec.wheels.back().left, before);
  EXPECT_EQ(rec.odometry.size(), steps);  // no increment across the outage
  EXPECT_EQ(board.tracker().glitches(), 0u);
  EXPECT_EQ(board.tracker().gaps(), 0u);
  driveStraight(board, seq, t, counts, 0.3, 2);
  ASSERT_EQ(rec.odometry.size(), steps + 2);
  EXPECT_EQ(rec.wheels.back().left - before,
            std::llround(40000.0 + 2 * 0.3 * 0.05 * thesisRobot().limits.counts_per_metre) - 40000);
  EXPECT_NEAR(rec.odometry.back().pose.x - pose.x, 2 * 0.3 * 0.05, 2e-3);
}

TEST(EncoderBoard, WheelSpeedCommandsKeepTheCurvatureWhenLimited) {
  EncoderBoard board(thesisRobot(), {});
  const auto [l, r] = EncoderBoard::wheelSpeeds(1.0, 2.0, 0.5);
  EXPECT_DOUBLE_EQ(l, 0.5);
  EXPECT_DOUBLE_EQ(r, 1.5);
  const auto bytes = board.wheelSpeedCommand(l, r);
  std::vector<p::Frame> frames;
  p::FrameDecoder d([&](const p::Frame& f) { frames.push_back(f); }, [](p::FrameError) {});
  d.feed(bytes);
  d.feed(board.wheelSpeedCommand(std::nan(""), 0.2));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].type, p::msg::kSetWheelSpeeds);
  EXPECT_EQ(frames[1].sequence, frames[0].sequence + 1);
  const auto speeds = p::decodeWheelSpeeds(frames[0].payload);
  ASSERT_TRUE(speeds.ok());
  EXPECT_EQ(speeds.value->left_mm_s, 333);  // scaled by 1/1.5
  EXPECT_EQ(speeds.value->right_mm_s, 1000);
  const auto stop = p::decodeWheelSpeeds(frames[1].payload);
  EXPECT_EQ(stop.value->left_mm_s, 0);
  EXPECT_EQ(stop.value->right_mm_s, 0);
}

}  // namespace
}  // namespace boards
}  // namespace robot_driver
