// End to end: the thesis's sonar mapping (4.7.2) in a simulated room. A turret-like sonar takes 24
// readings 15 deg apart (25 deg cone, first echo within the cone, 5 m range) at 200 poses; the
// local map's patches feed the global map. The free interior must come out free and the walls
// likely occupied, with the default models and thresholds.
#include "fusion_core/environment/environment_map_config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_core::environment {
namespace {

// Walls through cell centres: x = +-6.05, y = +-4.55 (an obstacle fills the cell of its echo).
double rayRange(double x, double y, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  double t = INFINITY;
  if (c > 1e-12) t = std::min(t, (6.05 - x) / c);
  if (c < -1e-12) t = std::min(t, (-6.05 - x) / c);
  if (s > 1e-12) t = std::min(t, (4.55 - y) / s);
  if (s < -1e-12) t = std::min(t, (-4.55 - y) / s);
  return t;
}

// A sonar reports its first echo: the nearest wall point within its 25 deg cone.
double sonarRange(double x, double y, double yaw) {
  double t = INFINITY;
  for (int k = -25; k <= 25; ++k) t = std::min(t, rayRange(x, y, yaw + k * 0.5 * M_PI / 180.0));
  return t > 5.0 ? INFINITY : t;
}

double wallDistance(double x, double y) {
  return std::min(std::min(6.05 - x, x + 6.05), std::min(4.55 - y, y + 4.55));
}

TEST(MapBuilding, SonarScansOfARoomGiveFreeInteriorAndOccupiedWalls) {
  const EnvironmentMapConfig config = EnvironmentMapConfig::thesisDefaults();
  const EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  const SensorSettings& ring = models.sensor("sonar_ring");
  SonarEvidence evidence = config.sonarEvidence(ring);
  LocalMapParams local_params = config.localParams(models, ring);
  local_params.forgetting = ForgettingFactor{};  // map building: no forgetting (thesis 4.7.2)
  const GridGeometry g = config.grid.geometry();
  LocalMap local(g, local_params);
  GlobalMap global(g, config.globalParams(models));
  ASSERT_TRUE(global.addSensor("sonar"));
  for (int k = 0; k < 200; ++k) {
    const double x = -4.0 + 8.0 * (k % 100) / 99.0, y = k < 100 ? -1.5 : 1.5, yaw = 0.05 * k;
    for (int i = 0; i < 24; ++i) {
      const double a = yaw + i * 15.0 * M_PI / 180.0;
      local.assimilate(evidence, config.sonarReading(sonarRange(x, y, a), {x, y, a}));
    }
    ASSERT_TRUE(global.applyPatch("sonar", local.takeChanges()));
  }
  EXPECT_EQ(evidence.counters().rejected(), 0u);
  int wall = 0, wall_occupied = 0, wall_likely = 0, inner = 0, inner_free = 0, inner_occupied = 0;
  int side_cells[4] = {0, 0, 0, 0}, side_likely[4] = {0, 0, 0, 0};
  for (int y = -47; y < 47; ++y) {
    for (int x = -62; x < 62; ++x) {
      if (!global.known({x, y})) continue;
      const double cx = g.centerX(x), cy = g.centerY(y), d = wallDistance(cx, cy);
      const bool occupied = global.belief({x, y}) >= 0.64;
      if (std::fabs(d) < 0.05) {
        ++wall;
        wall_occupied += occupied;
        wall_likely += global.belief({x, y}) > 0.5;
        const int side = std::fabs(6.05 - cx) < 0.1   ? 0
                         : std::fabs(cx + 6.05) < 0.1 ? 1
                         : std::fabs(4.55 - cy) < 0.1 ? 2
                                                      : 3;
        ++side_cells[side];
        side_likely[side] += global.belief({x, y}) > 0.5;
      } else if (d > 0.3) {
        ++inner;
        inner_free += global.belief({x, y}) < 0.5;
        inner_occupied += occupied;
      }
    }
  }
  EXPECT_GT(inner, 9000);                   // the interior was observed
  EXPECT_GT(inner_free, 0.97 * inner);      // and is free
  EXPECT_LT(inner_occupied, 0.01 * inner);  // phantom obstacles are rare
  // Walls: more likely occupied than free nearly everywhere; above the 0.64 threshold only where
  // hit repeatedly from close enough (the sonar's CPT weakens with range: seen only from 2-5 m,
  // a wall cell saturates at 0.69 (3 m) to 0.64 (4 m), thesis 4.5.3 Case IV).
  EXPECT_GT(wall, 300);
  EXPECT_GT(wall_likely, 0.9 * wall);
  EXPECT_GT(wall_occupied, 0.1 * wall);
  for (int side = 0; side < 4; ++side) {
    EXPECT_GT(side_likely[side], 0.8 * side_cells[side]) << "wall " << side;
  }
}

}  // namespace
}  // namespace fusion_core::environment
