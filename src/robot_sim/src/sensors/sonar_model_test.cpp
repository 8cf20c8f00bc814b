#include "robot_sim/sensors/sonar_model.h"

#include <gtest/gtest.h>

#include <map>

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

TEST(TraceEcho, PerpendicularWallGivesTheDistanceToItsSurface) {
  const World w = worldWith(testing::room(10.0));
  // The east wall's face is at x = 9.9: the range is the geometry's, not a cell centre's.
  for (const double x : {5.0, 5.013, 5.0371}) {
    const Echo e = traceEcho(w, {x, 5.0, 0.0}, beam());
    ASSERT_TRUE(e.found) << x;
    EXPECT_NEAR(e.range, 9.9 - x, 1e-9) << x;
    EXPECT_NEAR(e.point.x(), 9.9, 1e-9);
    EXPECT_NEAR(e.point.y(), 5.0, 1e-9);
  }
}

TEST(TraceEcho, APostOffTheAxisEchoesFromItsNearestPointInTheBeam) {
  OccupancyGrid g = testing::emptyGrid(10.0, 10.0);
  testing::fillBox(g, 7.0, 5.6, 7.05, 5.65);  // one 5 cm cell: [7.0, 7.05] x [5.6, 5.65]
  const World w = worldWith(g);
  const Echo e = traceEcho(w, {5.0, 5.0, degToRad(15)}, beam());
  ASSERT_TRUE(e.found);
  // Its lower-left corner is the nearest point of the square (the beam holds it all).
  EXPECT_NEAR(e.range, std::hypot(2.0, 0.6), 1e-9);
  EXPECT_NEAR(e.off_axis, std::atan2(0.6, 2.0) - degToRad(15), 1e-9);
}

TEST(TraceEcho, ObliqueWallReflectsAwayUnlessWithinTheCriticalAngle) {
  const World w = worldWith(testing::room(10.0));
  // Facing the east wall at 40 degrees: the nearest part of the wall in the beam is seen
  // beyond the critical angle: a specular miss.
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

TEST(TraceEcho, NearerObjectsHideFartherOnes) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 6.0, 4.0, 6.2, 6.0);  // a panel across the beam, its face at x = 6
  const World w = worldWith(g);
  const Echo e = traceEcho(w, {5.0, 5.0, 0.0}, beam());
  ASSERT_TRUE(e.found);
  EXPECT_FALSE(e.too_close);
  EXPECT_NEAR(e.range, 1.0, 1e-9);
}

TEST(TraceEcho, AnObstacleInTheDeadZoneIsTooCloseNotFreeSpace) {
  OccupancyGrid g = testing::room(10.0);
  testing::fillBox(g, 6.0, 4.0, 6.2, 6.0);
  const World w = worldWith(g);
  // From 0.2 m the panel echoes while the receiver is blanked: detected, too close to time;
  // it does not let the pulse through to the wall behind it.
  const Echo e = traceEcho(w, {5.8, 5.0, 0.0}, beam());
  EXPECT_TRUE(e.found);
  EXPECT_TRUE(e.too_close);
  EXPECT_NEAR(e.range, 0.2, 1e-9);
  // A transducer pressed against the panel (inside its cell) is too close as well.
  EXPECT_TRUE(traceEcho(w, {6.01, 5.0, 0.0}, beam()).too_close);
  // Whatever the noise, misses and false echoes draw, the reading is "too close".
  SonarParameters p = beam();
  p.miss_probability = 0.5;
  p.spurious_probability = 0.5;
  RandomStream r(2, "sonar");
  for (int i = 0; i < 200; ++i) {
    const SonarMeasurement m = measureSonar(e, e.range, p, r);
    ASSERT_TRUE(m.echo);
    ASSERT_TRUE(m.too_close);
    ASSERT_EQ(m.range, 0.0);
  }
  // Just beyond the dead zone the range is timed.
  const Echo timed = traceEcho(w, {5.6, 5.0, 0.0}, beam());
  ASSERT_TRUE(timed.found);
  EXPECT_FALSE(timed.too_close);
  EXPECT_NEAR(timed.range, 0.4, 1e-9);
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

// The fraction of pulses that detect a small post (diffuse) at `range`, `off_axis` degrees off
// the beam's axis, over many pulses.
double detectionRate(double range, double off_axis_deg, int pulses = 300) {
  OccupancyGrid g = testing::emptyGrid(6.5, 8.0);
  const double a = degToRad(off_axis_deg);
  const Eigen::Vector2d post(1.0 + range * std::cos(a), 4.0 + range * std::sin(a));
  testing::fillBox(g, post.x() - 0.05, post.y() - 0.05, post.x() + 0.05, post.y() + 0.05);
  const World w = worldWith(g);
  RandomStream r(11, "amplitude");
  int heard = 0;
  for (int i = 0; i < pulses; ++i) heard += firePulse(w, {1.0, 4.0, 0.0}, beam(), r).found;
  return heard / double(pulses);
}

TEST(EchoAmplitude, DetectionFallsOffWithTheOffAxisAngle) {
  // At 3 m a post on the axis is always heard; the probability falls smoothly through the
  // nominal cone's edge (12.5 degrees) instead of stepping from 1 to 0 there.
  const double rates[] = {detectionRate(3.0, 0.0), detectionRate(3.0, 8.0),
                          detectionRate(3.0, 11.0), detectionRate(3.0, 13.0),
                          detectionRate(3.0, 20.0)};
  EXPECT_GT(rates[0], 0.99);
  for (int i = 1; i < 5; ++i) EXPECT_LT(rates[i], rates[i - 1] + 0.02) << i;
  EXPECT_GT(rates[1], 0.7);
  EXPECT_GT(rates[2], 0.05);  // inside the cone, but weak
  EXPECT_LT(rates[2], 0.9);
  EXPECT_LT(rates[3], rates[1] - 0.3);
  EXPECT_EQ(rates[4], 0.0);
  // Nearer, the same angle is heard better: the beam's useful width shrinks with the range.
  EXPECT_GT(detectionRate(1.0, 13.0), 0.95);
  EXPECT_GT(detectionRate(1.0, 13.0), rates[3] + 0.3);
}

TEST(EchoAmplitude, DetectionFallsOffWithTheRange) {
  SonarParameters p = beam();
  double last = echoAmplitude(p, 0.3, 0.0, true);
  for (double r = 0.5; r <= 5.0; r += 0.5) {
    const double a = echoAmplitude(p, r, 0.0, true);
    EXPECT_LT(a, last) << r;
    last = a;
  }
  // The model's own figures: 30 dB on the axis at 1 m for a plane, 20 dB less at the edge.
  EXPECT_NEAR(echoAmplitude(p, 1.0, 0.0, false), 30.0, 1e-12);
  EXPECT_NEAR(echoAmplitude(p, 1.0, p.half_angle, false), 10.0, 1e-12);
  EXPECT_NEAR(detectionProbability(p, 0.0), 0.5, 1e-12);
  EXPECT_NEAR(detectionProbability(p, 3.0), 0.8413, 1e-4);
  // A post near the maximum range on the axis is not always heard; at 2 m it is.
  EXPECT_GT(detectionRate(2.0, 0.0), 0.99);
  EXPECT_LT(detectionRate(4.8, 0.0), 0.9);
  EXPECT_GT(detectionRate(4.8, 0.0), 0.1);
}

TEST(BeamCells, HoldsExactlyTheSquaresThatMeetTheSectorByTheirNearestPoint) {
  const GridGeometry g(0.1, {0.0, 0.0}, 60, 60);
  const Pose2 pose{2.537, 3.011, degToRad(33)};
  const double half = degToRad(20), range = 2.2;
  const auto cells = beamCells(g, pose, half, range, [](const CellIndex&) { return true; });
  std::map<std::pair<int, int>, double> found;
  double last = 0.0;
  for (const BeamCell& b : cells) {
    EXPECT_GE(b.range, last);
    last = b.range;
    EXPECT_LE(std::abs(b.off_axis), half + 1e-12);
    EXPECT_TRUE(found.emplace(std::make_pair(b.cell.x, b.cell.y), b.range).second);
  }
  // Brute force: sample every square finely; a sample in the sector means the square meets it,
  // and no sample is nearer than the nearest point.
  const int k = 24;
  int meeting = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      double nearest = 1e9;
      for (int i = 0; i <= k; ++i) {
        for (int j = 0; j <= k; ++j) {
          const Eigen::Vector2d q =
              g.origin() + g.resolution() * Eigen::Vector2d(x + i / double(k), y + j / double(k));
          const Eigen::Vector2d v = q - pose.position();
          if (v.norm() <= range && std::abs(wrapAngle(std::atan2(v.y(), v.x()) - pose.yaw)) <= half)
            nearest = std::min(nearest, v.norm());
        }
      }
      if (nearest > 1e8) continue;
      ++meeting;
      const auto it = found.find({x, y});
      ASSERT_NE(it, found.end()) << "cell " << x << ", " << y << " meets the sector";
      EXPECT_LE(it->second, nearest + 1e-9);
      EXPECT_GE(it->second, nearest - g.resolution() / k * 1.5);
    }
  }
  EXPECT_GT(meeting, 100);
  // Cells it found that no sample reached are slivers thinner than the sampling.
  EXPECT_LE(found.size(), static_cast<std::size_t>(meeting) + 12);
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
