#include "robot_sim/sim/real_time_pacer.h"

#include <gtest/gtest.h>

#include <thread>

namespace robot_sim {
namespace {

double wallSeconds(RealTimePacer::Clock::time_point since) {
  return std::chrono::duration<double>(RealTimePacer::Clock::now() - since).count();
}

TEST(RealTimePacer, HoldsSimulatedTimeToTheFactor) {
  RealTimePacer pacer(20.0);
  const auto t0 = RealTimePacer::Clock::now();
  pacer.start(0.0);
  for (int i = 1; i <= 100; ++i) ASSERT_TRUE(pacer.wait(i * 0.01));  // 1 s simulated
  EXPECT_GE(wallSeconds(t0), 1.0 / 20.0);
  EXPECT_LE(pacer.achievedFactor(1.0), 20.0 * 1.001);
}

TEST(RealTimePacer, FactorZeroNeverSleeps) {
  RealTimePacer pacer(0.0);
  const auto t0 = RealTimePacer::Clock::now();
  for (int i = 1; i <= 1000; ++i) pacer.wait(i * 10.0);
  EXPECT_LT(wallSeconds(t0), 0.5);
}

TEST(RealTimePacer, ReanchorsWhenItFallsBehind) {
  RealTimePacer pacer(1000.0, 0.01);
  pacer.start(0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // work that took too long
  EXPECT_FALSE(pacer.wait(0.001));
  EXPECT_EQ(pacer.lags(), 1u);
  EXPECT_TRUE(pacer.wait(0.002));
}

}  // namespace
}  // namespace robot_sim
