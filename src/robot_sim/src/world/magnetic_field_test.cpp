#include "robot_sim/world/magnetic_field.h"

#include <gtest/gtest.h>

namespace robot_sim {
namespace {

TEST(MagneticField, DisturbanceTapersFromItsPeakToZeroAtItsRadius) {
  MagneticField f(-2.0, {{"cabinet", {5, 5}, 2.0, 12.0}, {"motor", {20, 20}, 1.0, -5.0}});
  EXPECT_DOUBLE_EQ(f.variationDeg(), -2.0);
  EXPECT_NEAR(f.disturbanceDeg({5, 5}), 12.0, 1e-12);
  EXPECT_NEAR(f.disturbanceDeg({6, 5}), 6.0, 1e-12);  // half way: raised cosine = 1/2
  EXPECT_NEAR(f.disturbanceDeg({7.01, 5}), 0.0, 1e-12);
  EXPECT_NEAR(f.disturbanceDeg({20, 20}), -5.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.disturbanceDeg({0, 0}), 0.0);
  EXPECT_THROW(MagneticField(0.0, {{"bad", {0, 0}, 0.0, 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace robot_sim
