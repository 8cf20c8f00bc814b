#include "fusion_core/environment/cone_iterator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>

namespace fusion_core::environment {
namespace {

// Independent definition: centre within max_range and |angle to the axis| <= half (atan2).
// Returns 0 outside, 1 inside, 2 too close to the border to call.
int bruteForce(const GridGeometry& g, CellIndex c, const SensorPose& p, double half, double range) {
  const double dx = g.centerX(c.x) - p.x, dy = g.centerY(c.y) - p.y;
  const double d = std::hypot(dx, dy);
  if (d == 0.0) return 1;
  const double angle = std::remainder(std::atan2(dy, dx) - p.yaw, 2.0 * M_PI);
  if (std::fabs(d - range) < 1e-9 || std::fabs(std::fabs(angle) - half) < 1e-9) return 2;
  return (d <= range && std::fabs(angle) <= half) ? 1 : 0;
}

void checkAgainstBruteForce(const GridGeometry& g, const SensorPose& p, double half, double range) {
  std::map<std::pair<int, int>, int> visits;
  for (ConeIterator it(g, p, half, range); !it.isPastEnd(); ++it) {
    const ConeCell& c = *it;
    ++visits[{c.index.x, c.index.y}];
    const double dx = g.centerX(c.index.x) - p.x, dy = g.centerY(c.index.y) - p.y;
    EXPECT_NEAR(c.distance, std::hypot(dx, dy), 1e-5);
    if (std::hypot(dx, dy) > 1e-9) {
      EXPECT_NEAR(c.off_axis_angle, std::remainder(std::atan2(dy, dx) - p.yaw, 2.0 * M_PI), 1e-4);
    }
  }
  const CellBox box = g.boxOf(p.x - range - 1, p.y - range - 1, p.x + range + 1, p.y + range + 1);
  for (int y = box.min.y; y <= box.max.y; ++y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      const int expected = bruteForce(g, {x, y}, p, half, range);
      auto found = visits.find({x, y});
      const int count = found == visits.end() ? 0 : found->second;
      EXPECT_LE(count, 1) << "cell visited twice";
      if (expected != 2) {
        EXPECT_EQ(count, expected) << "cell " << x << "," << y << " pose " << p.x << "," << p.y
                                   << "," << p.yaw << " half " << half << " range " << range;
      }
    }
  }
}

TEST(ConeIterator, MatchesBruteForceForRandomCones) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), yaw(-M_PI, M_PI), half(0.02, 3.1),
      range(0.05, 3.0);
  const GridGeometry g(0.1, 0.0, 0.0);
  for (int trial = 0; trial < 120; ++trial) {
    checkAgainstBruteForce(g, {pos(rng), pos(rng), yaw(rng)}, half(rng), range(rng));
  }
}

TEST(ConeIterator, ThesisSonarConeAndFullCircle) {
  const GridGeometry g(0.1, 0.03, -0.02);
  const double half = 12.5 * M_PI / 180.0;
  for (double yaw : {0.0, 0.5 * M_PI, M_PI, -0.5 * M_PI, 0.3, 2.0}) {
    checkAgainstBruteForce(g, {0.31, -0.27, yaw}, half, 5.0);
  }
  checkAgainstBruteForce(g, {0.0, 0.0, 0.0}, M_PI, 1.0);      // a disc
  checkAgainstBruteForce(g, {0.0, 0.0, 1.0}, M_PI / 2, 1.0);  // a half disc
}

TEST(ConeIterator, CellCountApproachesTheSectorArea) {
  const GridGeometry g(0.1);
  const double half = 12.5 * M_PI / 180.0, range = 5.0;
  int count = 0;
  for (ConeIterator it(g, {0.0, 0.0, 0.7}, half, range); !it.isPastEnd(); ++it) ++count;
  const double area_cells = half * range * range / (0.1 * 0.1);  // (2 half / 2) r^2
  EXPECT_NEAR(count, area_cells, 0.05 * area_cells);
}

TEST(ConeIterator, RejectsBadArguments) {
  const GridGeometry g(0.1);
  EXPECT_THROW(ConeIterator(g, {NAN, 0.0, 0.0}, 0.2, 1.0), std::invalid_argument);
  EXPECT_THROW(ConeIterator(g, {0.0, 0.0, 0.0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ConeIterator(g, {0.0, 0.0, 0.0}, 4.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ConeIterator(g, {0.0, 0.0, 0.0}, 0.2, -1.0), std::invalid_argument);
  EXPECT_THROW(ConeIterator(g, {0.0, 0.0, 0.0}, 0.2, INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
