// End to end: the thesis's sonar mapping (4.7.2) in a simulated room. A turret-like sonar takes 24
// readings 15 deg apart (25 deg cone, first echo within the cone, 5 m range) at 200 poses; the
// local map's patches feed the global map. The free interior must come out free and the walls
// likely occupied, with the default models and thresholds.
#include "fusion_core/environment/environment_map_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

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

namespace fusion_core::environment {
namespace {

// A world of line segments (walls, object faces) for the thesis's 4.7.2 / 4.7.3 experiments.
struct Segment {
  double x0, y0, x1, y1;
};

// Distance along (cos yaw, sin yaw) from (x, y) to the nearest segment; +inf if none.
double castRay(const std::vector<Segment>& world, double x, double y, double yaw) {
  const double dx = std::cos(yaw), dy = std::sin(yaw);
  double best = INFINITY;
  for (const Segment& s : world) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double den = dx * ey - dy * ex;
    if (std::fabs(den) < 1e-12) continue;
    const double t = ((s.x0 - x) * ey - (s.y0 - y) * ex) / den;
    const double u = ((s.x0 - x) * dy - (s.y0 - y) * dx) / den;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

// First echo of a sonar: the nearest surface within its cone (Leonard-like, thesis 4.7.3).
double firstEcho(const std::vector<Segment>& world, double x, double y, double yaw,
                 double half_aperture_deg, double max_range) {
  double t = INFINITY;
  for (double a = -half_aperture_deg; a <= half_aperture_deg + 1e-9; a += 0.5) {
    t = std::min(t, castRay(world, x, y, yaw + a * M_PI / 180.0));
  }
  return t > max_range ? INFINITY : t;
}

std::vector<Segment> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0, x1, y0}, {x1, y0, x1, y1}, {x1, y1, x0, y1}, {x0, y1, x0, y0}};
}

double sigmoid(float logit) { return 1.0 / (1.0 + std::exp(-static_cast<double>(logit))); }

// Claim 27 (thesis 4.7.2, Figs 4-33/4-34): the real-sonar map with the simplest sensor, which
// reports only occupied cells with (0.8, 0.2); 16 turret scans 0.5 m apart, 24 bearings 15 deg
// apart, 10 cm cells, prior 0.5, no forgetting. Every cell ever hit stays above 0.5 (false echoes
// persist); the 0.64 threshold removes false echoes seen once, not an error repeated at one place
// (the thesis's column and corners). With this sonar model a single echo stays below 0.64 beyond
// about 2.9 m (at 1 m it would reach 0.73), so the single false echoes are placed at 3.5 m.
TEST(MapBuilding, OccupiedOnlySonarKeepsEveryEchoAndTheThresholdRemovesSingleOnes) {
  const EnvironmentMapConfig config = [] {
    EnvironmentMapConfig c = EnvironmentMapConfig::thesisDefaults();
    c.sonar.free_space = false;  // "reports only occupied cells"
    return c;
  }();
  const EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  const SensorSettings& turret = models.sensor("sonar_turret");
  ASSERT_DOUBLE_EQ(turret.model->positiveReading().occupied, 0.8);  // thesis 4.7.2: (0.8, 0.2)
  ASSERT_DOUBLE_EQ(turret.model->positiveReading().free, 0.2);
  LocalMapParams params = config.localParams(models, turret);
  params.forgetting = ForgettingFactor{};  // no forgetting (Fig 4-34a)
  const GridGeometry g = config.grid.geometry();
  const std::vector<Segment> room = box(-6.05, -4.55, 6.05, 4.55);
  const double repeated_x = 0.5, repeated_y = 0.5;  // where one false echo keeps recurring
  // The same readings with and without the false echoes: the cells only the first map knows are
  // the false echoes' cells.
  SonarEvidence evidence = config.sonarEvidence(turret), clean_evidence = evidence;
  LocalMap map(g, params), clean(g, params);
  std::map<std::pair<std::int32_t, std::int32_t>, int> false_hits;  // 1 = one single false echo
  for (int scan = 0; scan < 16; ++scan) {
    const double x = -3.5 + 0.5 * scan, y = -1.5;
    const double to_repeated = std::atan2(repeated_y - y, repeated_x - x);
    for (int i = 0; i < 24; ++i) {
      const double yaw = i * 15.0 * M_PI / 180.0;
      const double range = firstEcho(room, x, y, yaw, 12.5, 5.0);
      clean.assimilate(clean_evidence, config.sonarReading(range, {x, y, yaw}));
      double reported = range;
      if (i == 5 && scan % 5 == 3) reported = 3.5;  // a false echo seen once (scans 3, 8, 13)
      if (std::fabs(std::remainder(yaw - to_repeated, 2.0 * M_PI)) <= 7.5 * M_PI / 180.0) {
        reported = std::hypot(repeated_x - x, repeated_y - y);  // the same false echo, every scan
      }
      const RangeReading reading = config.sonarReading(reported, {x, y, yaw});
      if (reported != range) {
        // A cell is "hit once" if one false echo reached it, and that echo was a single one.
        const int weight = reported == 3.5 ? 1 : 100;
        for (const CellEvidence& e : SonarEvidence(evidence).cells(g, reading))
          false_hits[{e.cell.x, e.cell.y}] += weight;
      }
      map.assimilate(evidence, reading);
    }
  }
  int hit = 0, single = 0, wall_occupied = 0;
  double repeated_max = 0.0;
  const CellBox known = map.observedBox();
  for (std::int32_t cy = known.min.y; cy <= known.max.y; ++cy) {
    for (std::int32_t cx = known.min.x; cx <= known.max.x; ++cx) {
      const CellIndex c{cx, cy};
      if (!map.observed(c)) continue;
      ++hit;
      const double b = sigmoid(map.messageLogRatio(c));
      EXPECT_GT(b, 0.5) << cx << "," << cy;  // every echo stays stored (Fig 4-34a)
      const double x = g.centerX(cx), y = g.centerY(cy);
      if (clean.observed(c)) {
        wall_occupied += b > 0.64;
        continue;
      }
      if (std::hypot(x - repeated_x, y - repeated_y) < 0.1)
        repeated_max = std::max(repeated_max, b);
      if (false_hits[{cx, cy}] == 1) {
        ++single;
        EXPECT_LT(b, 0.64) << cx << "," << cy;  // removed by the threshold (Fig 4-34b)
      }
    }
  }
  EXPECT_GT(hit, 300);
  EXPECT_GT(single, 15);          // the three single false echoes' arcs
  EXPECT_GE(repeated_max, 0.64);  // a repeated error is not removed
  EXPECT_GT(wall_occupied, 40);   // the walls hit repeatedly are
  EXPECT_EQ(evidence.counters().rejected(), 0u);
}

}  // namespace
}  // namespace fusion_core::environment

namespace fusion_core::environment {
namespace {

// The thesis's 4.7.3 set-up, shared by the claim-28 runs: a room with a box object; the robot
// drives along +x without turning; a 12-sonar ring every 0.5 m, vision images facing +x.
struct SonarVisionRun {
  EnvironmentMapConfig config = EnvironmentMapConfig::thesisDefaults();
  EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  GridGeometry g = config.grid.geometry();
  LocalMap sonar_map{g, noForgetting("sonar_ring")};
  LocalMap vision_map{g, noForgetting("vision")};
  std::vector<Segment> world;

  LocalMapParams noForgetting(const std::string& sensor) const {
    LocalMapParams p = config.localParams(models, models.sensor(sensor));
    p.forgetting = ForgettingFactor{};
    return p;
  }

  // front_wall_bias: added to vision's range on the front wall (x = 4.05), the thesis's
  // sonar/vision disagreement on that wall.
  void run(int images, double front_wall_bias) {
    world = box(-3.05, -2.05, 4.05, 2.05);
    for (const Segment& s : box(1.05, -1.35, 1.65, -0.75)) world.push_back(s);  // the object
    SonarEvidence sonar = config.sonarEvidence(models.sensor("sonar_ring"));
    for (int k = 0; k < 10; ++k) {
      const double x = -2.5 + 0.5 * k;
      for (int i = 0; i < 12; ++i) {
        const double yaw = i * 30.0 * M_PI / 180.0;
        sonar_map.assimilate(
            sonar, config.sonarReading(firstEcho(world, x, 0.0, yaw, 12.5, 5.0), {x, 0.0, yaw}));
      }
    }
    VisionScanEvidence vision = config.visionEvidence(models.sensor("vision"));
    std::vector<float> ranges(90);
    for (int k = 0; k < images; ++k) {
      const double x = -2.5 + 0.5 * (k % 4);  // four camera poses, repeated if images > 4
      RangeScan scan;
      scan.pose = {x, 0.0, 0.0};
      scan.angle_increment = config.vision.field_of_view / ranges.size();
      scan.angle_min = -0.5 * config.vision.field_of_view + 0.5 * scan.angle_increment;
      scan.min_range = config.vision.min_range;
      scan.max_range = config.vision.max_range;
      for (std::size_t b = 0; b < ranges.size(); ++b) {
        const double yaw = scan.angle_min + b * scan.angle_increment;
        double r = castRay(world, x, 0.0, yaw);
        if (std::fabs(x + r * std::cos(yaw) - 4.05) < 1e-6) r += front_wall_bias / std::cos(yaw);
        ranges[b] = static_cast<float>(r);
      }
      scan.ranges = ranges.data();
      scan.count = ranges.size();
      ASSERT_FALSE(vision_map.assimilate(vision, scan).rejected);
    }
  }
  // Beliefs with prior 0.5: 0.5 where the map has no message.
  static double belief(const LocalMap& m, CellIndex c) {
    return m.observed(c) ? sigmoid(m.messageLogRatio(c)) : 0.5;
  }
  double fused(CellIndex c) const {
    const float s = sonar_map.observed(c) ? sonar_map.messageLogRatio(c) : 0.0f;
    const float v = vision_map.observed(c) ? vision_map.messageLogRatio(c) : 0.0f;
    return sigmoid(s + v);
  }
  CellIndex cellAt(double x, double y) const { return g.cellOf(x, y); }
};

// Claim 28 (thesis 4.7.3, Figs 4-35..4-37): vision (45 deg, the robot never turns) maps only what
// lies ahead; it detects the front corner that sonar cannot (a sonar's first echo is the nearest
// surface in its cone, never a concave corner); the object's faces seen by both are fused above
// either sensor; with a vision range error on the front wall the fusion of that wall fails; four
// images do not confirm what only vision sees far away, more images raise it.
TEST(MapBuilding, SonarAndVisionMap) {
  SonarVisionRun run;
  run.run(4, 0.0);
  // Vision observed only cells inside its 45 deg field of view from some camera pose.
  const CellBox seen = run.vision_map.observedBox();
  int vision_cells = 0;
  for (std::int32_t cy = seen.min.y; cy <= seen.max.y; ++cy) {
    for (std::int32_t cx = seen.min.x; cx <= seen.max.x; ++cx) {
      if (!run.vision_map.observed({cx, cy})) continue;
      ++vision_cells;
      const double x = run.g.centerX(cx), y = run.g.centerY(cy);
      bool in_view = false;
      for (int k = 0; k < 4; ++k) {
        const double dx = x - (-2.5 + 0.5 * k);
        in_view = in_view || (dx > 0.0 && std::fabs(std::atan2(y, dx)) <= 23.5 * M_PI / 180.0);
      }
      ASSERT_TRUE(in_view) << x << "," << y;
    }
  }
  EXPECT_GT(vision_cells, 500);
  // The front corner (4.05, 2.05) is 17-22 deg off the camera axis: vision sees it, sonar not.
  const CellIndex corner = run.cellAt(4.0, 2.0);
  EXPECT_FALSE(run.sonar_map.observed(corner) &&
               SonarVisionRun::belief(run.sonar_map, corner) > 0.5);
  EXPECT_GT(SonarVisionRun::belief(run.vision_map, corner), 0.5);
  EXPECT_GT(run.fused(corner), 0.5);
  // The object's near face (x = 1.05): where both sensors call it occupied, the fusion is above
  // either.
  int both = 0;
  for (double y = -1.35; y <= -0.75; y += 0.1) {
    const CellIndex c = run.cellAt(1.05, y);
    const double s = SonarVisionRun::belief(run.sonar_map, c);
    const double v = SonarVisionRun::belief(run.vision_map, c);
    if (s > 0.5 && v > 0.5) {
      ++both;
      EXPECT_GT(run.fused(c), std::max(s, v)) << y;
    }
  }
  EXPECT_GE(both, 2);

  // Vision places the front wall 0.3 m too far: on the wall sonar found, vision now reports free
  // space, and the fused wall falls below what sonar alone had.
  SonarVisionRun biased;
  biased.run(4, 0.3);
  int wall = 0, sonar_occupied = 0, fused_occupied = 0;
  for (double y = -1.45; y <= 1.45; y += 0.1) {
    const CellIndex c = biased.cellAt(4.0, y);
    const double s = SonarVisionRun::belief(biased.sonar_map, c);
    if (!(s > 0.5) || !biased.vision_map.observed(c)) continue;
    ++wall;
    EXPECT_LT(biased.fused(c), s) << y;
    sonar_occupied += s > 0.64;
    fused_occupied += biased.fused(c) > 0.64;
  }
  EXPECT_GE(wall, 5);
  EXPECT_LT(fused_occupied, sonar_occupied);

  // What only vision sees far away (the front wall's ends, 5-7 m from the cameras): repeated
  // images raise it until its evidence saturates, but with this vision model its CPT at that
  // range caps it below 0.64 (claim 12): four images, or forty, do not confirm it; only a closer
  // view would (the thesis: "repeat the measurements").
  SonarVisionRun one, many;
  one.run(1, 0.0);
  many.run(40, 0.0);
  int far = 0;
  for (double y = -1.95; y <= 1.95; y += 0.1) {
    const CellIndex c = run.cellAt(4.0, y);
    if (run.sonar_map.observed(c) || !run.vision_map.observed(c) || !one.vision_map.observed(c))
      continue;
    ++far;
    const double b1 = SonarVisionRun::belief(one.vision_map, c);
    const double b4 = SonarVisionRun::belief(run.vision_map, c);
    const double b40 = SonarVisionRun::belief(many.vision_map, c);
    EXPECT_GT(b1, 0.5) << y;
    EXPECT_GT(b4, b1) << y;
    EXPECT_GE(b40, b4 - 1e-6) << y;
    EXPECT_LT(b40, 0.64) << y;
  }
  EXPECT_GE(far, 1);
}

}  // namespace
}  // namespace fusion_core::environment

namespace fusion_core::environment {
namespace {

// tau0 (s) of a sensor's information forgetting in the nodes' mapping configuration
// (src/fusion_nodes/config/environment_fusion.yaml, `forgetting_time_constant`; <= 0 = off).
double mappingForgetting(const std::string& node) {
  const YAML::Node yaml = YAML::LoadFile(FUSION_NODES_ENVIRONMENT_FUSION_CONFIG);
  const double tau = yaml[node]["forgetting_time_constant"].as<double>();
  return tau > 0.0 ? tau : INFINITY;
}

// One sonar of the belt at the origin looking along +x into open space (no echo within range);
// a person crosses its beam 2 m ahead at 0.5 m/s. Another sonar looks at a wall 3 m to the left
// (+y, the nodes' mapping range) only for the first 5 s and again after `revisit_s`, a third sees a
// wall 1.5 m behind all the time. Readings every 0.2 s, the sensor's forgetting applied every
// period (the sensor nodelet may apply it less often: LocalMap::forget is exact for any elapsed
// time). Beliefs with prior 0.5.
struct TrailRun {
  double trail_cleared_s = INFINITY;  // first time every trail cell is below 0.64 (after it left)
  double wall_left_min = 1.0;         // lowest belief of the left wall's best cell before revisit
  double wall_behind_min = 1.0;       // lowest belief of the wall behind after it was first seen
};

TrailRun runTrail(const std::string& model, double tau, double revisit_s, double duration_s) {
  EnvironmentMapConfig config = EnvironmentMapConfig::thesisDefaults();
  config.sonar.no_echo_is_free = false;  // the mapping configuration: no echo is no evidence
  const EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  const SensorSettings& sensor = models.sensor(model);
  LocalMapParams params = config.localParams(models, sensor);
  params.forgetting.time_constant = tau;
  const GridGeometry g = config.grid.geometry();
  LocalMap map(g, params);
  SonarEvidence evidence = config.sonarEvidence(sensor);
  const std::vector<Segment> behind = {{-1.5, -3.0, -1.5, 3.0}}, left = {{-3.0, 3.0, 3.0, 3.0}};
  // The walls' cells: the echo arcs of their sonars' readings.
  auto arc = [&](const std::vector<Segment>& wall, double yaw) {
    std::vector<CellIndex> cells;
    SonarEvidence e = evidence;
    const RangeReading r = config.sonarReading(firstEcho(wall, 0, 0, yaw, 12.5, 5.0), {0, 0, yaw});
    for (const CellEvidence& c : e.cells(g, r))
      if (c.kind == EvidenceKind::kOccupied) cells.push_back(c.cell);
    return cells;
  };
  const std::vector<CellIndex> left_cells = arc(left, M_PI / 2), behind_cells = arc(behind, M_PI);
  std::vector<CellIndex> trail;
  TrailRun out;
  const double dt = 0.2, period = params.forgetting.period;
  double since_forget = 0.0;
  for (double t = 0.0; t < duration_s; t += dt) {
    const double person_y = -1.5 + 0.5 * t;  // a 0.4 m wide person, in the beam for ~2 s
    std::vector<Segment> ahead;
    if (person_y < 1.5) ahead.push_back({2.0, person_y - 0.2, 2.0, person_y + 0.2});
    const double r_ahead = firstEcho(ahead, 0.0, 0.0, 0.0, 12.5, 5.0);
    map.assimilate(evidence, config.sonarReading(r_ahead, {0.0, 0.0, 0.0}));
    if (std::isfinite(r_ahead)) {
      for (const CellEvidence& e : evidence.cells(g, config.sonarReading(r_ahead, {0.0, 0.0, 0.0})))
        if (e.kind == EvidenceKind::kOccupied) trail.push_back(e.cell);
    }
    map.assimilate(evidence,
                   config.sonarReading(firstEcho(behind, 0, 0, M_PI, 12.5, 5.0), {0.0, 0.0, M_PI}));
    if (t < 5.0 || t >= revisit_s) {
      map.assimilate(evidence, config.sonarReading(firstEcho(left, 0, 0, M_PI / 2, 12.5, 5.0),
                                                   {0.0, 0.0, M_PI / 2}));
    }
    since_forget += dt;
    if (since_forget >= period - 1e-9) {
      map.forget(since_forget);
      since_forget = 0.0;
    }
    auto belief = [&](CellIndex c) {
      return map.observed(c) ? 1.0 / (1.0 + std::exp(-double(map.messageLogRatio(c)))) : 0.5;
    };
    auto best = [&](const std::vector<CellIndex>& cells) {
      double b = 0.0;
      for (const CellIndex& c : cells) b = std::max(b, belief(c));
      return b;
    };
    if (t > 1.0) out.wall_behind_min = std::min(out.wall_behind_min, best(behind_cells));
    if (t > 1.0 && t < revisit_s) out.wall_left_min = std::min(out.wall_left_min, best(left_cells));
    if (person_y >= 1.5 && !std::isfinite(out.trail_cleared_s)) {
      bool cleared = !trail.empty();
      for (const CellIndex& c : trail) cleared = cleared && belief(c) < 0.64;
      if (cleared) out.trail_cleared_s = t - 6.0;  // seconds since the person left the beam
    }
  }
  return out;
}

// Claim 22 / thesis 4.6 ("moving objects leave a trail ... the forgetting factor"): where later
// readings see no echo (open space, no_echo_is_free false) free space never clears the trail of
// a person who crossed a sonar's beam; the thesis's sensor forgetting does. Table 6-2's values
// (the models': tau0 10 s belt / 20 s turrets) clear it in seconds but also fade a wall that is
// not re-observed for a minute; the mapping configuration's slower values keep such a wall above
// the 0.64 threshold for the corridor mission (72 s; test/environment_fusion.test) and still
// clear the trail within ten minutes. A wall seen continuously stays occupied (claim 21).
TEST(MapBuilding, SensorForgettingClearsATrailFreeSpaceCannot) {
  constexpr double kMission = 72.0;  // s, test/environment_fusion.test's route
  const TrailRun off = runTrail("sonar_ring", INFINITY, kMission, 200.0);
  EXPECT_TRUE(std::isinf(off.trail_cleared_s));  // free space alone: the trail stays
  EXPECT_GE(off.wall_left_min, 0.64);
  const TrailRun table = runTrail("sonar_ring", 10.0, kMission, 60.0);
  EXPECT_LT(table.trail_cleared_s, 10.0);
  EXPECT_GE(table.wall_behind_min, 0.64);  // re-observed: stays
  EXPECT_LT(table.wall_left_min, 0.64);    // not re-observed for 67 s: lost from the map
  for (const auto& [node, model] :
       {std::pair<std::string, std::string>{"environment_sonar_belt", "sonar_ring"},
        {"environment_turrets", "sonar_turret"}}) {
    const double tau = mappingForgetting(node);
    ASSERT_TRUE(std::isfinite(tau)) << node << ": the mapping configuration must forget";
    const TrailRun mapping = runTrail(model, tau, kMission, 700.0);
    EXPECT_LT(mapping.trail_cleared_s, 600.0) << node;
    EXPECT_GE(mapping.wall_left_min, 0.64) << node;
    EXPECT_GE(mapping.wall_behind_min, 0.64) << node;
  }
}

}  // namespace
}  // namespace fusion_core::environment
