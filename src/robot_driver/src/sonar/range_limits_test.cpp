#include "robot_driver/sonar/range_limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace sonar {
namespace {

TEST(RangeLimits, Rep117Semantics) {
  EXPECT_EQ(classifyRange(true, 1.0, 0.3, 5.0), RangeClass::kValid);
  EXPECT_EQ(classifyRange(true, 0.3, 0.3, 5.0), RangeClass::kValid);
  EXPECT_EQ(classifyRange(false, 1.0, 0.3, 5.0), RangeClass::kNoEcho);
  EXPECT_EQ(classifyRange(true, 0.1, 0.3, 5.0), RangeClass::kTooClose);
  EXPECT_EQ(classifyRange(true, 5.5, 0.3, 5.0), RangeClass::kTooFar);
  EXPECT_FLOAT_EQ(rep117Range(RangeClass::kValid, 1.25), 1.25f);
  EXPECT_TRUE(std::isinf(rep117Range(RangeClass::kNoEcho, 0.0)));
  EXPECT_GT(rep117Range(RangeClass::kNoEcho, 0.0), 0.0f);
  EXPECT_LT(rep117Range(RangeClass::kTooClose, 0.1), 0.0f);
  EXPECT_GT(rep117Range(RangeClass::kTooFar, 6.0), 0.0f);
}

}  // namespace
}  // namespace sonar
}  // namespace robot_driver
