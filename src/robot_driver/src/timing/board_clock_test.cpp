#include "robot_driver/timing/board_clock.h"

#include <gtest/gtest.h>

#include <random>

namespace robot_driver {
namespace timing {
namespace {

TEST(ToBoardMicros, WrapsModulo32Bits) {
  EXPECT_EQ(toBoardMicros(1.5), 1500000u);
  EXPECT_EQ(toBoardMicros(4294.967296), 0u);
  EXPECT_EQ(toBoardMicros(-1e-6), 0xFFFFFFFFu);
}

TEST(BoardClock, RecoversMeasurementTimesFromDelayedFrames) {
  // Board clock 1000 s behind the host; frames arrive 2..30 ms after the measurement.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> delay(0.002, 0.030);
  BoardClock clock;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double measured = 5000.0 + i * 0.05;
    const double stamp = clock.toHost(toBoardMicros(measured - 1000.0), measured + delay(rng));
    if (i > 50) worst = std::max(worst, std::fabs(stamp - measured));
  }
  // After a few frames the offset is bounded by the smallest delay seen (2 ms + jitter).
  EXPECT_LT(worst, 0.004);
  EXPECT_EQ(clock.resets(), 0u);
}

TEST(BoardClock, FollowsTheBoardClockThroughItsWrap) {
  BoardClock clock;
  const double wrap = 4294.967296;
  double last = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double board = wrap - 1.0 + i * 0.02;  // crosses 2^32 us halfway
    const double stamp = clock.toHost(toBoardMicros(board), 100.0 + i * 0.02 + 0.001);
    if (i > 0) {
      EXPECT_NEAR(stamp - last, 0.02, 1e-6);
    }
    last = stamp;
  }
  EXPECT_EQ(clock.resets(), 0u);
}

TEST(BoardClock, StampIsNeverAfterReception) {
  BoardClock clock;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> delay(0.0, 0.1);
  for (int i = 0; i < 500; ++i) {
    const double receive = 10.0 + i * 0.1 + delay(rng);
    EXPECT_LE(clock.toHost(toBoardMicros(i * 0.1), receive), receive + 1e-12);
  }
}

TEST(UnwrapNear, FindsTheBoardTimeNearestTheReference) {
  const double wrap = 4294.967296;
  EXPECT_NEAR(unwrapNear(toBoardMicros(12.345678), 12.4), 12.345678, 1e-9);
  EXPECT_NEAR(unwrapNear(toBoardMicros(12.5), 12.4), 12.5, 1e-9);
  // Across the wrap, both ways.
  EXPECT_NEAR(unwrapNear(toBoardMicros(wrap + 0.01), wrap - 0.02), wrap + 0.01, 1e-9);
  EXPECT_NEAR(unwrapNear(toBoardMicros(3 * wrap - 0.01), 3 * wrap + 0.02), 3 * wrap - 0.01, 1e-9);
  // Near ROS time 0 a board time from before it is negative (the caller rejects it).
  EXPECT_NEAR(unwrapNear(toBoardMicros(-0.003), 0.001), -0.003, 1e-9);
}

// A host whose reception is delayed by latency spikes: isolated ones on 5 % of the frames,
// and a loaded period that lasts twice the one-way window, during which every frame and
// answer is late by 20 to 300 ms. Board clock 1000 s behind and 30 ppm slow.
struct LoadedHost {
  std::mt19937 rng{11};
  std::uniform_real_distribution<double> jitter{0.0, 0.001};
  std::uniform_real_distribution<double> spike{0.02, 0.3};
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  static double boardAt(double host) { return (host - 1000.0) * (1.0 - 30e-6); }
  bool loaded(double t) const { return t > 60.0 && t < 120.0; }
  double late(double t) {
    double d = jitter(rng);
    if (loaded(t) || unit(rng) < 0.05) d += spike(rng);
    return d;
  }
  // The host reads its serial port in order: a late byte delays those behind it.
  double receive(double arrival) { return last = std::max(last, arrival + late(arrival)); }
  double last = 0.0;
};

// Worst stamp error (s) of frames every 50 ms after the first 5 s, with IDENT round trips
// every 2 s when `round_trips`.
double worstStampError(bool round_trips) {
  LoadedHost host;
  BoardClock clock;
  double worst = 0.0;
  for (int i = 0; i < 200 * 20; ++i) {
    const double measured = 1.0 + i * 0.05;
    const double receive = host.receive(measured + 0.0015);  // 1.5 ms on the line
    const double stamp = clock.toHost(toBoardMicros(LoadedHost::boardAt(measured)), receive);
    if (measured > 5.0) worst = std::max(worst, std::fabs(stamp - measured));
    if (round_trips && i % 40 == 0) {
      const double sent = measured + host.late(measured);  // the request waits for the host too
      const double answered = sent + 0.001;
      const double back = host.receive(answered + 0.001);
      clock.onRoundTrip(toBoardMicros(LoadedHost::boardAt(answered)), sent, back);
    }
  }
  return worst;
}

TEST(BoardClock, RoundTripsKeepStampsThroughHostLatencySpikes) {
  // Bounded by half the best round trip (~1 ms) plus the drift over the loaded minute.
  EXPECT_LT(worstStampError(true), 0.005);
  // Without round trips the one-way minimum rises once the load outlasts its window.
  EXPECT_GT(worstStampError(false), 0.015);
}

TEST(BoardClock, RejectsLateAndStaleRoundTrips) {
  BoardClock clock;
  for (int i = 0; i < 20; ++i) clock.toHost(toBoardMicros(i * 0.05), 500.0 + i * 0.05 + 0.002);
  EXPECT_TRUE(clock.onRoundTrip(toBoardMicros(1.0005), 501.0, 501.001));
  EXPECT_NEAR(clock.offset(), 500.0, 1e-6);
  EXPECT_NEAR(clock.errorBound(), 0.0005, 1e-6);
  // Late: a 0.2 s round trip.
  EXPECT_FALSE(clock.onRoundTrip(toBoardMicros(1.1), 501.0, 501.2));
  // Stale: answers to earlier requests, 2 s and 0.8 s old, taken for the one sent at 503.
  EXPECT_FALSE(clock.onRoundTrip(toBoardMicros(1.0), 503.0, 503.001));
  EXPECT_FALSE(clock.onRoundTrip(toBoardMicros(2.2), 503.0, 503.001));
  // Older than the last frame by more than max_backstep: stale, not a board reset.
  EXPECT_FALSE(clock.onRoundTrip(toBoardMicros(0.1), 503.0, 503.001));
  EXPECT_EQ(clock.roundTrips(), 1u);
  EXPECT_EQ(clock.lateRoundTrips(), 4u);
  EXPECT_EQ(clock.resets(), 0u);
  EXPECT_NEAR(clock.toHost(toBoardMicros(3.2), 503.25), 503.2, 1e-5);
}

TEST(BoardClock, RestartsWhenTheBoardResetsOrHostTimeJumpsBack) {
  BoardClock clock;
  clock.toHost(toBoardMicros(100.0), 50.0);
  clock.toHost(toBoardMicros(100.1), 50.1);
  // Board reset: its clock restarts near zero.
  EXPECT_NEAR(clock.toHost(toBoardMicros(0.01), 50.2), 50.2, 1e-9);
  EXPECT_EQ(clock.resets(), 1u);
  // Host (simulated) time restarts.
  EXPECT_NEAR(clock.toHost(toBoardMicros(0.2), 1.0), 1.0, 1e-9);
  EXPECT_EQ(clock.resets(), 2u);
}

}  // namespace
}  // namespace timing
}  // namespace robot_driver
