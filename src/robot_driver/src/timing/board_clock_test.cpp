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
  BoardClock clock(30.0);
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
