#include "robot_sim/sensors/sonar_model.h"

#include <gtest/gtest.h>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

SonarParameters beam() {
  SonarParameters p;
  p.half_angle = degToRad(12.5);
  p.min_range = 0.3;
  p.max_range = 5.0;
  p.critical_angle = degToRad(20);
  return p;
}

World worldWith(OccupancyGrid g) { return World(std::move(g), SurfaceParameters{}, {}); }

TEST(TraceEcho, PerpendicularWallGivesItsDistance) {
  const World w = worldWith(testing::room(10.0));
  const Echo e = traceEcho(w, {5.0, 5.0, 0.0}, beam());  // the east wall's face is at x = 9.9
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.range, 4.9, 0.03);
}

TEST(TraceEcho, ObliqueWallReflectsAwayUnlessWithinTheCriticalAngle) {
  const World w = worldWith(testing::room(10.0));
  // Facing the east wall at 40 degrees: the nearest part of the wall in the beam is seen at
  // 27.5 degrees, beyond the critical angle: a specular miss.
  EXPECT_FALSE(traceEcho(w, {7.5, 5.0, degToRad(40)}, beam()).found);
  // At 25 degrees the beam's edge meets the wall at 12.5 degrees: an echo, a bit longer than
  // the perpendicular distance.
  const Echo e = traceEcho(w, {7.5, 5.0, degToRad(25)}, beam());
  ASSERT_TRUE(e.found);
  EXPECT_GT(e.range, 2.4);
  EXPECT_LT(e.range, 2.4 / std::cos(degToRad(25)));
}

TEST(TraceEcho, CornersEchoFromAnyAngle) {
  const World w = worldWith(testing::room(10.0));
  // Looking into the north-east corner along the diagonal: both walls at 45 degrees, yet the
  // corner returns the pulse.
  const Eigen::Vector2d from(7.0, 7.0);
  const Echo e = traceEcho(w, {from.x(), from.y(), degToRad(45)}, beam());
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.range, (Eigen::Vector2d(9.9, 9.9) - from).norm(), 0.1);
}

TEST(TraceEcho, NearerObjectsHideFartherOnesAndTheDeadZoneMasks) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 6.0, 4.0, 6.2, 6.0);  // a panel across the beam
  const World w = worldWith(g);
  const Echo e = traceEcho(w, {5.0, 5.0, 0.0}, beam());
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.range, 1.0, 0.03);
  // From 0.2 m, the panel is in the dead zone and hides the wall: no echo at all.
  const Echo masked = traceEcho(w, {5.8, 5.0, 0.0}, beam());
  EXPECT_FALSE(masked.found);
  EXPECT_TRUE(masked.masked_by_dead_zone);
}

TEST(TraceEcho, NothingBeyondTheMaximumRange) {
  const World w = worldWith(testing::room(20.0));
  EXPECT_FALSE(traceEcho(w, {5.0, 10.0, 0.0}, beam()).found);  // wall at 14.9 m
}

TEST(TraceEcho, SeesMovingObstacles) {
  MovingObstacleSpec s;
  s.name = "person";
  s.radius = 0.25;
  s.path = {{7.0, 5.0}};
  World w(testing::room(10.0), SurfaceParameters{}, {MovingObstacle(s)});
  const Echo e = traceEcho(w, {5.0, 5.0, 0.0}, beam());
  ASSERT_TRUE(e.found);
  EXPECT_NEAR(e.range, 1.75, 0.05);
}

TEST(MeasureSonar, NoiseMissesAndSpuriousEchoesHaveTheConfiguredRates) {
  SonarParameters p = beam();
  p.range_stddev = 0.02;
  p.range_stddev_per_metre = 0.0;
  p.miss_probability = 0.1;
  p.spurious_probability = 0.05;
  Echo echo;
  echo.found = true;
  echo.range = 4.0;
  RandomStream r(5, "sonar");
  const int n = 20000;
  int misses = 0, spurious = 0, good = 0;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const SonarMeasurement m = measureSonar(echo, echo.range, p, r);
    if (!m.echo) {
      ++misses;
    } else if (std::abs(m.range - 4.0) > 0.15) {
      ++spurious;
    } else {
      ++good;
      sum += m.range;
      sum2 += m.range * m.range;
    }
  }
  // Spurious echoes before 4 m win: 5 % x (3.7 / 4.7) of the readings; they also fill misses.
  EXPECT_NEAR(misses / double(n), 0.1 * (1 - 0.05), 0.01);
  EXPECT_NEAR(spurious / double(n), 0.05 * (3.55 / 4.7), 0.008);
  const double mean = sum / good;
  EXPECT_NEAR(mean, 4.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / good - mean * mean), 0.02, 0.002);
}

}  // namespace
}  // namespace robot_sim
