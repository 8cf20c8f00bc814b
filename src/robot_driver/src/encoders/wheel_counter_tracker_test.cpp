#include "robot_driver/encoders/wheel_counter_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace encoders {
namespace {

using Status = WheelCounterTracker::Status;

// The thesis robot (config/robot.yaml): 2000 counts/rev, 0.10 m wheels, 1 m/s, 20 Hz.
CounterLimits thesisRobot() {
  CounterLimits l;
  l.counts_per_metre = 2000.0 / (2.0 * M_PI * 0.10);
  l.max_speed = 1.0;
  return l;
}

// An encoder on the motor shaft behind a 100:1 gearbox: 100x the counts per metre.
CounterLimits motorShaftEncoder() {
  CounterLimits l = thesisRobot();
  l.counts_per_metre *= 100.0;
  return l;
}

uint16_t rawOf(double counts, int direction = 1) {
  const int64_t c = std::llround(counts) * direction;
  return static_cast<uint16_t>(static_cast<uint64_t>(c));
}

// True wheel counts of a drive; the tracker reports them relative to the first sample.
struct Drive {
  double t = 0.0, left = 0.0, right = 0.0;
  double left0 = 0.0, right0 = 0.0;
};

// Drives both wheels at constant speeds for `seconds`, sampling at `rate`, and checks the
// unwrapped counts against the truth at every sample.
void driveAndCheck(WheelCounterTracker& tracker, Drive& d, double v_left, double v_right,
                   double rate, double seconds) {
  const CounterLimits& l = tracker.limits();
  const int samples = static_cast<int>(seconds * rate);
  for (int i = 0; i < samples; ++i) {
    d.t += 1.0 / rate;
    d.left += v_left * l.counts_per_metre / rate;
    d.right += v_right * l.counts_per_metre / rate;
    const auto u = tracker.update(rawOf(d.left, l.left_direction),
                                  rawOf(d.right, l.right_direction), d.t, v_left, v_right);
    ASSERT_EQ(u.status, Status::kOk) << "sample " << i;
    ASSERT_EQ(tracker.left(), std::llround(d.left) - std::llround(d.left0)) << "sample " << i;
    ASSERT_EQ(tracker.right(), std::llround(d.right) - std::llround(d.right0)) << "sample " << i;
  }
}

Drive start(WheelCounterTracker& tracker, double left, double right) {
  Drive d;
  d.left = d.left0 = left;
  d.right = d.right0 = right;
  const CounterLimits& l = tracker.limits();
  EXPECT_EQ(
      tracker.update(rawOf(left, l.left_direction), rawOf(right, l.right_direction), 0.0, 0, 0)
          .status,
      Status::kFirst);
  return d;
}

TEST(CheckReadRate, ThesisRobotIsFarFromTheLimit) {
  EXPECT_FALSE(checkReadRate(thesisRobot(), 20.0));
  EXPECT_FALSE(checkReadRate(thesisRobot(), 0.2));  // 23900 counts per reading: still fine
  EXPECT_TRUE(checkReadRate(thesisRobot(), 0.1));
  EXPECT_TRUE(checkReadRate(thesisRobot(), 0.0));
}

TEST(CheckReadRate, MotorShaftEncoderNeedsAFastReadRate) {
  EXPECT_FALSE(checkReadRate(motorShaftEncoder(), 16.0));
  const auto error = checkReadRate(motorShaftEncoder(), 10.0);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("half the 16-bit"), std::string::npos);
}

TEST(WheelCounterTracker, WrapsAtMaximumSpeedForwardThenBackward) {
  const CounterLimits l = thesisRobot();
  WheelCounterTracker tracker(l);
  Drive d = start(tracker, 65000.0, 100.0);  // raw counters close to a wrap
  // 150 s at 1 m/s: 477000 counts, more than 7 wraps each way.
  driveAndCheck(tracker, d, l.max_speed, l.max_speed, 20.0, 150.0);
  EXPECT_GT(tracker.left(), 7 * 65536);
  driveAndCheck(tracker, d, -l.max_speed, -l.max_speed, 20.0, 300.0);
  EXPECT_LT(tracker.left(), -7 * 65536);
  // Spinning in place at full speed: the wheels wrap in opposite directions.
  driveAndCheck(tracker, d, -l.max_speed, l.max_speed, 20.0, 150.0);
  EXPECT_EQ(tracker.glitches(), 0u);
}

TEST(WheelCounterTracker, WrapsAtMaximumSpeedWithReversedCounters) {
  CounterLimits l = thesisRobot();
  l.left_direction = -1;  // the left encoder counts down when driving forward
  WheelCounterTracker tracker(l);
  Drive d = start(tracker, 10.0, 65530.0);
  driveAndCheck(tracker, d, l.max_speed, l.max_speed, 20.0, 100.0);
  driveAndCheck(tracker, d, -l.max_speed, -l.max_speed, 20.0, 100.0);
  EXPECT_EQ(tracker.glitches(), 0u);
}

TEST(WheelCounterTracker, MotorShaftEncoderWrapsEveryFewReadingsAtMaximumSpeed) {
  // 19900 counts per reading at 16 Hz: a wrap every 3.3 readings, in both directions.
  const CounterLimits l = motorShaftEncoder();
  WheelCounterTracker tracker(l);
  Drive d = start(tracker, 0.0, 0.0);
  driveAndCheck(tracker, d, l.max_speed, l.max_speed, 16.0, 20.0);
  driveAndCheck(tracker, d, -l.max_speed, -l.max_speed, 16.0, 40.0);
  driveAndCheck(tracker, d, l.max_speed, -l.max_speed, 16.0, 20.0);
  EXPECT_EQ(tracker.glitches(), 0u);
}

TEST(WheelCounterTracker, UnambiguousIntervalIsHalfTheCounterAtTheGlitchLimit) {
  // Thesis robot: 32764 counts at 1.5 m/s x 3183 counts/m: 6.86 s; motor shaft: 69 ms.
  EXPECT_NEAR(WheelCounterTracker(thesisRobot()).unambiguousInterval(),
              (32768.0 - 4.0) / (1.5 * thesisRobot().counts_per_metre), 1e-12);
  EXPECT_NEAR(WheelCounterTracker(thesisRobot()).unambiguousInterval(), 6.862, 1e-3);
  EXPECT_NEAR(WheelCounterTracker(motorShaftEncoder()).unambiguousInterval(), 0.0686, 1e-4);
}

TEST(WheelCounterTracker, IntervalsUpToTheUnambiguousTravelKeepEveryCount) {
  // Just inside the limit, the fastest possible motion in either direction is still exact.
  const CounterLimits l = thesisRobot();
  for (double v : {1.5, -1.5}) {
    WheelCounterTracker tracker(l);
    const double dt = 0.99 * tracker.unambiguousInterval();
    const double motion = v * l.counts_per_metre * dt;  // +-32436 counts
    tracker.update(rawOf(65000), rawOf(65000), 0.0, v, v);
    const auto u = tracker.update(rawOf(65000 + motion), rawOf(65000 + motion), dt, v, v);
    ASSERT_EQ(u.status, Status::kOk) << v;
    EXPECT_EQ(tracker.left(), std::llround(65000 + motion) - 65000) << v;
    EXPECT_EQ(tracker.gaps(), 0u);
  }
}

TEST(WheelCounterTracker, AGapLongerThanTheUnambiguousTravelResynchronisesWithoutGuessing) {
  // Five readings lost on the motor-shaft encoder: 99500 counts of motion at full speed,
  // more than a counter revolution. The raw counters cannot tell how many wraps happened.
  const CounterLimits l = motorShaftEncoder();
  for (double v : {l.max_speed, -l.max_speed, 0.0}) {
    WheelCounterTracker tracker(l);
    tracker.update(0, 0, 0.0, v, v);
    const double dt = 6.0 / 16.0;
    const double motion = v * l.counts_per_metre * dt;
    const auto u = tracker.update(rawOf(motion), rawOf(motion), dt, v, v);
    ASSERT_EQ(u.status, Status::kGap) << v;
    EXPECT_NEAR(u.dt, dt, 1e-12);
    EXPECT_EQ(u.left_delta, 0);
    EXPECT_EQ(u.right_delta, 0);
    EXPECT_EQ(tracker.left(), 0) << v;  // no counts invented
    EXPECT_EQ(tracker.gaps(), 1u);
    EXPECT_EQ(tracker.glitches(), 0u);
    // Re-anchored on the gap's sample: the next reading continues from it.
    const double next = motion + v * l.counts_per_metre / 16.0;
    const auto after = tracker.update(rawOf(next), rawOf(next), dt + 1.0 / 16.0, v, v);
    ASSERT_EQ(after.status, Status::kOk) << v;
    EXPECT_EQ(tracker.left(), std::llround(next) - std::llround(motion)) << v;
  }
}

TEST(WheelCounterTracker, AStalledThesisRobotLinkIsAGapEvenAtRest) {
  // 10 s without samples: the robot could have driven 15 m; the counters cannot say.
  struct Sample {
    uint16_t count;
    double t, speed;
    Status status;
  };
  const Sample samples[] = {{100, 0.0, 0.0, Status::kFirst},
                            {100, 10.0, 0.0, Status::kGap},
                            {110, 10.05, 0.3, Status::kOk}};
  WheelCounterTracker tracker(thesisRobot());
  for (const Sample& s : samples) {
    EXPECT_EQ(tracker.update(s.count, s.count, s.t, s.speed, s.speed).status, s.status) << s.t;
  }
  EXPECT_EQ(tracker.left(), 10);
}

TEST(WheelCounterTracker, ResetStartsFromTheNextSampleAndKeepsTheCounts) {
  WheelCounterTracker tracker(thesisRobot());
  tracker.update(0, 0, 0.0, 0.2, 0.2);
  ASSERT_EQ(tracker.update(30, 30, 0.05, 0.2, 0.2).status, Status::kOk);
  tracker.reset();  // the link was reconnected; the board restarted its counters and clock
  EXPECT_EQ(tracker.update(40000, 7, 0.01, 0.2, 0.2).status, Status::kFirst);
  EXPECT_EQ(tracker.update(40010, 17, 0.06, 0.2, 0.2).status, Status::kOk);
  EXPECT_EQ(tracker.left(), 40);
  EXPECT_EQ(tracker.right(), 40);
  EXPECT_EQ(tracker.glitches(), 0u);
  EXPECT_EQ(tracker.resyncs(), 0u);
}

TEST(WheelCounterTracker, ByteReadGlitchIsRejectedAndTheMotionKept) {
  const CounterLimits l = thesisRobot();
  WheelCounterTracker tracker(l);
  const double v = 1.0, per = v * l.counts_per_metre / 20.0;
  double counts = 1000.0;
  tracker.update(rawOf(counts), rawOf(counts), 0.0, v, v);
  counts += per;
  ASSERT_EQ(tracker.update(rawOf(counts), rawOf(counts), 0.05, v, v).status, Status::kOk);
  // The high byte read before a carry: -256 counts, within the speed limit (159 - 256 = -97
  // counts in 50 ms) but far from what the dynamo says.
  counts += per;
  const auto glitch =
      tracker.update(static_cast<uint16_t>(rawOf(counts) - 256), rawOf(counts), 0.10, v, v);
  EXPECT_EQ(glitch.status, Status::kGlitch);
  EXPECT_TRUE(glitch.left_glitch);
  EXPECT_FALSE(glitch.right_glitch);
  EXPECT_EQ(glitch.left_delta, 0);
  counts += per;
  const auto next = tracker.update(rawOf(counts), rawOf(counts), 0.15, v, v);
  ASSERT_EQ(next.status, Status::kOk);
  EXPECT_NEAR(next.dt, 0.10, 1e-12);  // carries both intervals
  EXPECT_EQ(tracker.left(), std::llround(counts) - 1000);
  EXPECT_EQ(tracker.glitches(), 1u);
}

TEST(WheelCounterTracker, JumpBeyondMaximumSpeedIsAGlitchEvenWithoutDynamo) {
  CounterLimits l = thesisRobot();
  l.dynamo_check = false;
  WheelCounterTracker tracker(l);
  tracker.update(0, 0, 0.0, 0, 0);
  EXPECT_EQ(tracker.update(5000, 0, 0.05, 0, 0).status, Status::kGlitch);
  EXPECT_EQ(tracker.update(200, 200, 0.10, 0, 0).status, Status::kOk);  // 200 < 1.5 x 318
  EXPECT_EQ(tracker.left(), 200);
}

TEST(WheelCounterTracker, ResynchronisesAfterRepeatedGlitches) {
  const CounterLimits l = thesisRobot();
  WheelCounterTracker tracker(l);
  tracker.update(30000, 30000, 0.0, 0, 0);
  tracker.update(30010, 30010, 0.05, 0.2, 0.2);
  // The board resets its counters to 0.
  EXPECT_EQ(tracker.update(0, 0, 0.10, 0, 0).status, Status::kGlitch);
  EXPECT_EQ(tracker.update(0, 0, 0.15, 0, 0).status, Status::kGlitch);
  EXPECT_EQ(tracker.update(0, 0, 0.20, 0, 0).status, Status::kResynced);
  EXPECT_EQ(tracker.update(5, 5, 0.25, 0.2, 0.2).status, Status::kOk);
  EXPECT_EQ(tracker.left(), 15);
  EXPECT_EQ(tracker.glitches(), 3u);
  EXPECT_EQ(tracker.resyncs(), 1u);
}

TEST(WheelCounterTracker, AFailedDynamoIsDistrustedAndTheCountsKept) {
  const CounterLimits l = thesisRobot();
  WheelCounterTracker tracker(l);
  const double v = 0.5, per = v * l.counts_per_metre / 20.0;
  double counts = 0.0, t = 0.0;
  tracker.update(0, 0, t, v, v);
  // The dynamos fail and read 0 while the wheels keep turning.
  std::vector<Status> statuses;
  for (int i = 0; i < 6; ++i) {
    counts += per;
    t += 0.05;
    statuses.push_back(tracker.update(rawOf(counts), rawOf(counts), t, 0.0, 0.0).status);
  }
  // The first interval is still consistent (the speed may have dropped within it); then two
  // rejections, after which the dynamo is distrusted and the counts accepted again.
  EXPECT_EQ(statuses, (std::vector<Status>{Status::kOk, Status::kGlitch, Status::kGlitch,
                                           Status::kOk, Status::kOk, Status::kOk}));
  EXPECT_FALSE(tracker.dynamoTrusted());
  EXPECT_EQ(tracker.dynamoDisagreements(), 3u);
  EXPECT_EQ(tracker.left(), std::llround(counts));  // no motion lost
  // The dynamos recover; a byte-read glitch is caught again.
  counts += per;
  t += 0.05;
  EXPECT_EQ(tracker.update(rawOf(counts), rawOf(counts), t, v, v).status, Status::kOk);
  EXPECT_TRUE(tracker.dynamoTrusted());
  counts += per;
  t += 0.05;
  EXPECT_EQ(
      tracker.update(static_cast<uint16_t>(rawOf(counts) - 256), rawOf(counts), t, v, v).status,
      Status::kGlitch);
}

TEST(WheelCounterTracker, StampsMustAdvance) {
  WheelCounterTracker tracker(thesisRobot());
  tracker.update(0, 0, 1.0, 0, 0);
  EXPECT_EQ(tracker.update(1, 1, 1.0, 0, 0).status, Status::kBadStamp);
  EXPECT_EQ(tracker.update(1, 1, 0.5, 0, 0).status, Status::kBadStamp);
  EXPECT_EQ(tracker.update(1, 1, 1.05, 0.0, 0.0).status, Status::kOk);
  EXPECT_EQ(tracker.left(), 1);
}

TEST(WheelCounterTracker, ReanchorsWhenTheBoardClockRestarts) {
  WheelCounterTracker tracker(thesisRobot());
  tracker.update(0, 0, 500.0, 0, 0);
  tracker.update(10, 10, 500.05, 0.2, 0.2);
  // The board rebooted: its clock and counters start again from zero.
  EXPECT_EQ(tracker.update(0, 0, 0.05, 0, 0).status, Status::kBadStamp);
  EXPECT_EQ(tracker.update(2, 2, 0.10, 0, 0).status, Status::kBadStamp);
  EXPECT_EQ(tracker.update(4, 4, 0.15, 0, 0).status, Status::kResynced);
  EXPECT_EQ(tracker.update(6, 6, 0.20, 0, 0).status, Status::kOk);
  EXPECT_EQ(tracker.left(), 12);
}

}  // namespace
}  // namespace encoders
}  // namespace robot_driver
