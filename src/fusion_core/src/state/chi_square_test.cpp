#include "fusion_core/state/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_core {
namespace state {
namespace {

TEST(ChiSquare, QuantilesMatchTables) {
  // Standard table values.
  EXPECT_NEAR(chiSquareQuantile(0.95, 1), 3.841459, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.99, 1), 6.634897, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.95, 3), 7.814728, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.99, 3), 11.344867, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.95, 4), 9.487729, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.025, 10), 3.246973, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.975, 60), 83.297672, 1e-4);
}

TEST(ChiSquare, CdfIsTheInverseOfTheQuantile) {
  for (int dof = 1; dof <= 12; ++dof) {
    for (double p : {0.01, 0.5, 0.9, 0.999}) {
      EXPECT_NEAR(chiSquareCdf(chiSquareQuantile(p, dof), dof), p, 1e-9);
    }
  }
  EXPECT_NEAR(chiSquareCdf(2.0, 2), 1.0 - std::exp(-1.0), 1e-12);
}

TEST(ChiSquareGate, GatesByDegreesOfFreedom) {
  ChiSquareGate gate(0.95);
  EXPECT_TRUE(gate.accepts(3.8, 1));
  EXPECT_FALSE(gate.accepts(3.9, 1));
  EXPECT_TRUE(gate.accepts(7.8, 3));
  EXPECT_FALSE(gate.accepts(1.0, 0));
  EXPECT_FALSE(gate.accepts(1.0, 13));
  ChiSquareGate open(1.0);
  EXPECT_TRUE(open.accepts(1e12, 2));
  EXPECT_THROW(ChiSquareGate(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace state
}  // namespace fusion_core
