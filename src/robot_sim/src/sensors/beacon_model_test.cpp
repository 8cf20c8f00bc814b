#include "robot_sim/sensors/beacon_model.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

TEST(BeaconModel, RangeIsTheThreeDimensionalDistanceWithNoise) {
  const World w(testing::room(10.0), SurfaceParameters{}, {});
  BeaconParameters p;
  p.range_stddev = 0.02;
  RandomStream r(3, "beacons");
  const Eigen::Vector3d rx(5, 5, 1.75), em(1, 2, 2.5);
  const double truth = (em - rx).norm();
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const BeaconMeasurement m = measureBeacon(w, rx, em, p, r);
    ASSERT_TRUE(m.valid);
    EXPECT_DOUBLE_EQ(m.true_range, truth);
    sum += m.range - truth;
    sum2 += (m.range - truth) * (m.range - truth);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.001);
}

TEST(BeaconModel, ObstaclesOccludeAndRangeIsLimited) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 3.0, 4.0, 3.3, 6.0);
  const World w(g, SurfaceParameters{}, {});
  BeaconParameters p;
  p.max_range = 6.0;
  RandomStream r(3, "beacons");
  const BeaconMeasurement hidden = measureBeacon(w, {5, 5, 1.75}, {1, 5, 2.5}, p, r);
  EXPECT_TRUE(hidden.occluded);
  EXPECT_FALSE(hidden.valid);
  EXPECT_TRUE(measureBeacon(w, {5, 5, 1.75}, {5, 9, 2.5}, p, r).valid);
  EXPECT_FALSE(measureBeacon(w, {1, 1, 1.75}, {9, 9, 2.5}, p, r).valid);  // 11.3 m
  // An emitter on a wall is not hidden by that wall.
  EXPECT_TRUE(lineOfSight(w, {5, 5}, {5, 9.95}, 0.15));
}

}  // namespace
}  // namespace robot_sim
