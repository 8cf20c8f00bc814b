#include "robot_driver/encoders/counter_unwrapper.h"

#include <gtest/gtest.h>

namespace robot_driver {
namespace encoders {
namespace {

TEST(CounterDelta, PlainDifferences) {
  EXPECT_EQ(counterDelta(100, 150), 50);
  EXPECT_EQ(counterDelta(150, 100), -50);
  EXPECT_EQ(counterDelta(7, 7), 0);
}

TEST(CounterDelta, WrapsForwardAndBackward) {
  EXPECT_EQ(counterDelta(65530, 4), 10);
  EXPECT_EQ(counterDelta(4, 65530), -10);
  EXPECT_EQ(counterDelta(0, 32767), 32767);
  EXPECT_EQ(counterDelta(0, 32768), -32768);
}

TEST(CounterUnwrapper, FollowsManyWrapsInBothDirections) {
  CounterUnwrapper u;
  uint16_t raw = 65000;
  EXPECT_EQ(u.update(raw), 0);
  int64_t truth = 0;
  for (int i = 0; i < 1000; ++i) {  // forward at 30000 counts per reading
    raw = static_cast<uint16_t>(raw + 30000);
    truth += 30000;
    EXPECT_EQ(u.update(raw), 30000);
  }
  for (int i = 0; i < 1500; ++i) {  // backward
    raw = static_cast<uint16_t>(raw - 25000);
    truth -= 25000;
    u.update(raw);
  }
  EXPECT_EQ(u.count(), truth);
}

}  // namespace
}  // namespace encoders
}  // namespace robot_driver
