#include "fusion_core/environment/global_map.h"

#include "fusion_core/environment/environment_map_config.h"

#include "fusion_core/environment/local_map.h"
#include "fusion_core/environment/map_server_io.h"
#include "fusion_core/environment/sensor_model.h"
#include "fusion_core/environment/window_iterator.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

namespace fusion_core::environment {
namespace {

const GridGeometry kGeometry(0.1);

QuantizedReliability q(float hit, float false_alarm) {
  return QuantizedReliability::from({hit, false_alarm});
}

TEST(GlobalMap, FusesLocalMapsExactlyAsTheCellNetwork) {
  LocalMap sonar(kGeometry, LocalMapParams{}), vision(kGeometry, LocalMapParams{});
  GlobalMap global(kGeometry, GlobalMapParams{});
  ASSERT_TRUE(global.addSensor("sonar"));
  ASSERT_TRUE(global.addSensor("vision"));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> lr(-1.5f, 1.5f), p(0.0f, 1.0f);
  const CellBox area = CellBox::of({-3, -3}, {3, 3});
  for (int round = 0; round < 20; ++round) {
    for (WindowIterator it(area); !it.isPastEnd(); ++it) {
      if (p(rng) < 0.5f) sonar.assimilate(*it, lr(rng), q(0.5f + 0.5f * p(rng), 0.3f * p(rng)));
      if (p(rng) < 0.3f) vision.assimilate(*it, lr(rng), q(0.6f + 0.4f * p(rng), 0.4f * p(rng)));
    }
    ASSERT_TRUE(global.applyPatch("sonar", sonar.takeChanges()));
    ASSERT_TRUE(global.applyPatch("vision", vision.takeChanges()));
  }
  global.setPrior({1, 1}, 0.8);
  int compared = 0;
  for (WindowIterator it(area); !it.isPastEnd(); ++it) {
    CellMessage messages[2];
    int count = 0;
    for (const LocalMap* m : {&sonar, &vision}) {
      if (m->observed(*it)) messages[count++] = message(m->evidence(*it), m->reliability(*it));
    }
    const double expected = belief(global.prior(*it), messages, count);
    EXPECT_NEAR(global.belief(*it), expected, 2e-5) << (*it).x << "," << (*it).y;
    EXPECT_EQ(global.known(*it), count > 0 || global.hasPrior(*it));
    ++compared;
  }
  EXPECT_EQ(compared, 49);
  EXPECT_DOUBLE_EQ(global.belief({100, 100}), 0.5);  // outside: the default prior
  EXPECT_FALSE(global.known({100, 100}));
}

TEST(GlobalMap, SensorsJoinAndLeaveAtRunTime) {
  GlobalMap global(kGeometry, GlobalMapParams{});
  EXPECT_TRUE(global.addSensor("sonar"));
  EXPECT_FALSE(global.addSensor("sonar"));
  EXPECT_FALSE(global.setMessage("vision", {0, 0}, 1.0f));  // unknown sensor: refused
  EXPECT_TRUE(global.setMessage("sonar", {0, 0}, 1.0f));
  EXPECT_TRUE(global.addSensor("vision"));
  EXPECT_TRUE(global.setMessage("vision", {0, 0}, 0.5f));
  EXPECT_TRUE(global.setMessage("vision", {9, 4}, 2.0f));
  EXPECT_NEAR(global.belief({0, 0}), 1.0 / (1.0 + std::exp(-1.5)), 1e-6);
  global.takeChanges();
  EXPECT_TRUE(global.removeSensor("vision"));
  EXPECT_FALSE(global.removeSensor("vision"));
  EXPECT_EQ(global.sensorNames(), std::vector<std::string>{"sonar"});
  EXPECT_NEAR(global.belief({0, 0}), 1.0 / (1.0 + std::exp(-1.0)), 1e-6);
  EXPECT_FALSE(global.known({9, 4}));
  // The cells the removed sensor had observed changed.
  EXPECT_EQ(global.takeChanges().box, CellBox::of({0, 0}, {9, 4}));
  // Rejoining starts without messages.
  EXPECT_TRUE(global.addSensor("vision"));
  EXPECT_NEAR(global.belief({0, 0}), 1.0 / (1.0 + std::exp(-1.0)), 1e-6);
  MapPatch bad;
  bad.box = CellBox::of({0, 0}, {1, 1});
  bad.message_log_ratio.assign(3, 0.0f);  // 4 cells expected
  EXPECT_FALSE(global.applyPatch("vision", bad));
}

TEST(GlobalMap, ChangedCellsAreReportedAsABoundingBoxOnce) {
  GlobalMapParams params;
  params.growth_chunk_cells = 16;
  GlobalMap global(kGeometry, params);
  global.addSensor("sonar");
  MapPatch patch;
  patch.box = CellBox::of({2, 2}, {6, 5});
  patch.message_log_ratio.assign(20, MapPatch::kNoMessage);
  patch.message_log_ratio[1 * 5 + 1] = 1.0f;  // cell (3, 3)
  patch.message_log_ratio[3 * 5 + 4] = 1.0f;  // cell (6, 5)
  ASSERT_TRUE(global.applyPatch("sonar", patch));
  MapChanges changes = global.takeChanges();
  EXPECT_EQ(changes.box, CellBox::of({3, 3}, {6, 5}));  // cells with a message, not the patch
  EXPECT_TRUE(changes.resized);
  changes = global.takeChanges();
  EXPECT_TRUE(changes.box.empty());
  EXPECT_FALSE(changes.resized);
  global.setMessage("sonar", {10, 1}, -1.0f);
  changes = global.takeChanges();
  EXPECT_EQ(changes.box, CellBox::of({10, 1}, {10, 1}));
  EXPECT_FALSE(changes.resized);  // still inside the first 16 x 16 chunk
  global.setMessage("sonar", {-1, 1}, -1.0f);
  EXPECT_TRUE(global.takeChanges().resized);
  // An update window exports exactly the changed box.
  const OccupancyRaster full = global.exportOccupancy();
  const OccupancyRaster part = global.exportOccupancy(CellBox::of({3, 3}, {6, 5}));
  EXPECT_EQ(part.width, 4);
  EXPECT_EQ(part.height, 3);
  EXPECT_EQ(part.first_cell, (CellIndex{3, 3}));
  const int x0 = part.first_cell.x - full.first_cell.x, y0 = part.first_cell.y - full.first_cell.y;
  for (int r = 0; r < part.height; ++r)
    for (int c = 0; c < part.width; ++c) EXPECT_EQ(part.at(c, r), full.at(x0 + c, y0 + r));
}

TEST(GlobalMap, ExportsOccupancyPercentAndUnknown) {
  GlobalMapParams params;
  GlobalMap global(kGeometry, params);
  global.addSensor("s");
  global.setMessage("s", {0, 0}, 3.0f);   // 0.9526
  global.setMessage("s", {1, 0}, -3.0f);  // 0.0474
  global.setMessage("s", {2, 0}, 0.2f);   // 0.5498
  global.setPrior({3, 0}, 0.8);
  const OccupancyRaster out = global.exportOccupancy(CellBox::of({0, 0}, {4, 0}));
  EXPECT_DOUBLE_EQ(out.resolution, 0.1);
  EXPECT_DOUBLE_EQ(out.origin_x, 0.0);
  ASSERT_EQ(out.width, 5);
  EXPECT_EQ(out.at(0, 0), 95);
  EXPECT_EQ(out.at(1, 0), 5);
  EXPECT_EQ(out.at(2, 0), 54);  // percent rounded toward 50
  EXPECT_EQ(out.at(3, 0), 80);
  EXPECT_EQ(out.at(4, 0), OccupancyRaster::kUnknown);  // never observed, no prior
  // map_server's scale mode on the beliefs, whatever params.export_mode says.
  OccupancyRaster scale;
  global.exportOccupancy(CellBox::of({0, 0}, {4, 0}), scale, OccupancyExportMode::kScale);
  EXPECT_EQ(scale.at(0, 0), 100);
  EXPECT_EQ(scale.at(1, 0), 0);
  EXPECT_EQ(scale.at(2, 0), 67);  // 99 (0.5498 - 0.36) / (0.64 - 0.36) = 67.1, truncated
  EXPECT_EQ(scale.at(3, 0), 100);
  EXPECT_EQ(scale.at(4, 0), OccupancyRaster::kUnknown);
  params.export_mode = OccupancyExportMode::kTrinary;
  GlobalMap trinary(kGeometry, params);
  trinary.addSensor("s");
  for (int i = 0; i < 3; ++i) {
    trinary.setMessage("s", {i, 0}, global.belief({i, 0}) > 0.9 ? 3.0f : (i == 1 ? -3.0f : 0.2f));
  }
  const OccupancyRaster t = trinary.exportOccupancy(CellBox::of({0, 0}, {2, 0}));
  EXPECT_EQ(t.at(0, 0), 100);
  EXPECT_EQ(t.at(1, 0), 0);
  EXPECT_EQ(t.at(2, 0), OccupancyRaster::kUnknown);  // between the thresholds
}

TEST(GlobalMap, PriorFromAnAprioriMapAndItsForgetting) {
  GlobalMapParams params;
  params.prior_forgetting.time_constant = 5.85;  // thesis 4.26: s = 0.95 per 0.3 s
  params.prior_forgetting.period = 0.3;
  GlobalMap global(kGeometry, params);
  OccupancyRaster apriori;
  apriori.resolution = 0.2;  // coarser than the grid: each pixel covers 2 x 2 cells
  apriori.origin_x = -0.2;
  apriori.origin_y = 0.0;
  apriori.width = 3;
  apriori.height = 1;
  apriori.data = {100, 0, -1};
  EXPECT_EQ(global.setPrior(apriori, PriorProbabilities{}), 8u);
  EXPECT_NEAR(global.prior({-2, 0}), 0.8, 1e-6);
  EXPECT_NEAR(global.prior({-1, 1}), 0.8, 1e-6);
  EXPECT_NEAR(global.prior({0, 0}), 0.2, 1e-6);
  EXPECT_FALSE(global.hasPrior({2, 0}));  // unknown pixel: no prior
  EXPECT_FALSE(global.known({2, 0}));
  global.forgetPrior(0.3);
  EXPECT_NEAR(global.prior({-2, 0}), 0.77, 1e-5);  // digest 7.4: 0.8 -> 0.77 after one step
  global.forgetPrior(0.3 * 9);
  const double c = 2.0 * std::exp(-0.3 / 5.85) - 1.0;                     // 0.90002 per step
  EXPECT_NEAR(global.prior({-2, 0}), 0.5 + 0.3 * std::pow(c, 10), 1e-6);  // 0.605
  EXPECT_NEAR(global.prior({0, 0}), 0.5 - 0.3 * std::pow(c, 10), 1e-6);
}

// The thesis's motivation for forgetting (4.6): an obstacle that moves away must leave the map.
class MovedObstacle : public ::testing::Test {
 protected:
  MovedObstacle()
      : local_(kGeometry, params()),
        global_(kGeometry, GlobalMapParams{}),
        evidence_(RangeEvidenceParams{}, ReliabilityLookup::fromModel(SonarModel(), 5.2, 0.25)) {
    global_.addSensor("sonar_ring");
  }
  static LocalMapParams params() {
    LocalMapParams p;
    p.forgetting.time_constant = 10.0;  // Table 6-2's sonar ring: 10 s, every 1 s
    p.forgetting.period = 1.0;
    return p;
  }
  void observe(double range) {
    RangeReading r;
    r.range = range;
    r.pose = {0.05, 0.05, 0.0};
    local_.assimilate(evidence_, r);
    global_.applyPatch("sonar_ring", local_.takeChanges());
  }
  void forget(double seconds) {
    local_.forget(seconds);
    global_.applyPatch("sonar_ring", local_.takeChanges());
  }
  int exported(CellIndex c) const { return global_.exportOccupancy(CellBox::of(c, c)).data[0]; }

  const CellIndex obstacle_ = kGeometry.cellOf(2.05, 0.05);
  LocalMap local_;
  GlobalMap global_;
  SonarEvidence evidence_;
};

TEST_F(MovedObstacle, ReobservedFreeItDisappears) {
  for (int i = 0; i < 10; ++i) observe(2.0);
  EXPECT_GE(global_.belief(obstacle_), 0.64);
  EXPECT_GE(exported(obstacle_), 64);
  // The obstacle is gone: the sonar now sees the wall behind it, through the old cell.
  int readings = 0;
  while (global_.belief(obstacle_) >= 0.5 && readings < 50) {
    observe(4.0);
    ++readings;
  }
  EXPECT_LT(global_.belief(obstacle_), 0.5);
  EXPECT_LE(readings, 5);  // bounded evidence: a strong contrary reading reacts fast (Fig 4-28b)
  // The wall behind is occupied, with the belief the sonar's CPT allows at 4 m: it saturates
  // below 1 and lower the farther the cell (thesis 4.5.3 Case IV): ~0.639 here.
  const double wall = global_.belief(kGeometry.cellOf(4.05, 0.05));
  EXPECT_GT(wall, 0.6);
}

TEST_F(MovedObstacle, NotReobservedItFadesThroughForgetting) {
  for (int i = 0; i < 10; ++i) observe(2.0);
  EXPECT_GE(global_.belief(obstacle_), 0.64);
  double previous = global_.belief(obstacle_);
  int seconds = 0;
  while (global_.belief(obstacle_) >= 0.64 && seconds < 100) {
    forget(1.0);
    ++seconds;
    EXPECT_LT(global_.belief(obstacle_), previous);  // strictly fading
    previous = global_.belief(obstacle_);
  }
  EXPECT_LT(global_.belief(obstacle_), 0.64);
  EXPECT_GT(seconds, 1);
  forget(120.0);
  EXPECT_NEAR(global_.belief(obstacle_), 0.5, 1e-3);  // back to the prior: total ignorance
}

// An a-priori map under the default prior forgetting (config/environment_models.yaml): its
// walls and free cells keep their classes (>= 0.64, <= 0.36) through the robot's 30 min autonomy
// (thesis App. C) with the forgetting applied every second, unless a sensor contradicts them: a
// wall that is no longer there (a sonar sees through it) is free within a few readings. The
// thesis's own example value (tau0 5.85 s, eq. 4.26) would have lost the map in 13 s.
TEST(GlobalMap, AprioriMapOutlivesAMissionUnlessContradicted) {
  const EnvironmentMapConfig config = EnvironmentMapConfig::thesisDefaults();
  const EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  const GridGeometry g = config.grid.geometry();
  GlobalMap map(g, config.globalParams(models));
  ASSERT_TRUE(map.addSensor("sonar_ring"));
  OccupancyRaster apriori;  // 6 x 1 m: free, with a wall across x = 3.0 .. 3.1
  apriori.resolution = 0.1;
  apriori.width = 60;
  apriori.height = 10;
  apriori.data.assign(600, 0);
  for (int y = 0; y < 10; ++y) apriori.data[static_cast<std::size_t>(y * 60 + 30)] = 100;
  ASSERT_EQ(map.setPrior(apriori, config.prior_map), 600u);
  const CellIndex wall = g.cellOf(3.05, 0.55), removed = g.cellOf(3.05, 0.05);
  const CellIndex free = g.cellOf(1.55, 0.55);
  ASSERT_NEAR(map.belief(wall), 0.8, 1e-6);
  // The wall cell at y = 0.05 is gone: a sonar 1 m before it sees the far end through it. (From
  // 3 m this sonar's CPT is too weak to overturn a 0.8 prior alone: its free-space message is
  // at most ln 0.43, the prior's logit ln 4.)
  const SensorSettings& ring = models.sensor("sonar_ring");
  LocalMap local(g, config.localParams(models, ring));
  SonarEvidence evidence = config.sonarEvidence(ring);
  RangeReading through = config.sonarReading(3.5, {2.05, 0.05, 0.0});
  through.field_of_view = 2.0 * M_PI / 180.0;  // a narrow beam, along y = 0.05 only
  int readings = 0;
  for (; readings < 20 && map.belief(removed) >= 0.5; ++readings) {
    local.assimilate(evidence, through);
    ASSERT_TRUE(map.applyPatch("sonar_ring", local.takeChanges()));
  }
  EXPECT_LE(readings, 5);
  for (int second = 0; second < 1800; ++second) map.forgetPrior(1.0);
  EXPECT_GE(map.belief(wall), 0.64);  // still a wall after 30 min
  EXPECT_LE(map.belief(free), 0.36);  // still free
  EXPECT_LT(map.belief(removed), 0.5);
  EXPECT_NEAR(map.prior(wall), 0.5 + 0.3 * std::exp(-0.5), 2e-3);  // (2s-1)^1800 ~ e^-1800*2/tau
  for (int second = 0; second < 4 * 3600; ++second) map.forgetPrior(1.0);
  EXPECT_LT(map.belief(wall), 0.55);  // a day-old map has faded
}

TEST(GlobalMap, PriorFromAMapServerFile) {
  char dir[] = "/tmp/fusion_prior_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string base = dir;
  // 4 x 2 pixels of 0.1 m at (-0.2, 0.0), top row first: occupied, free, unknown, occupied.
  std::ofstream(base + "/lab.pgm", std::ios::binary)
      << "P2\n4 2\n255\n0 254 205 0\n254 254 254 254\n";
  std::ofstream(base + "/lab.yaml") << "image: lab.pgm\nresolution: 0.1\norigin: [-0.2, 0.0, 0.0]\n"
                                       "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  GlobalMap global(kGeometry, GlobalMapParams{});
  EXPECT_EQ(global.setPrior(readMapServerMap(base + "/lab.yaml"), PriorProbabilities{}), 7u);
  std::system(("rm -rf " + base).c_str());
  EXPECT_NEAR(global.prior({-2, 1}), 0.8, 1e-6);  // top-left pixel: image row 0 = map row 1
  EXPECT_NEAR(global.prior({-1, 1}), 0.2, 1e-6);
  EXPECT_FALSE(global.hasPrior({0, 1}));
  EXPECT_NEAR(global.prior({1, 1}), 0.8, 1e-6);
  EXPECT_NEAR(global.prior({0, 0}), 0.2, 1e-6);
  const OccupancyRaster out = global.exportOccupancy(CellBox::of({-2, 0}, {1, 1}));
  EXPECT_EQ(out.at(0, 1), 80);
  EXPECT_EQ(out.at(2, 1), OccupancyRaster::kUnknown);
}

TEST(GlobalMap, RefusesCellsBeyondItsExtent) {
  GlobalMapParams params;
  params.max_extent_cells = 100;
  GlobalMap global(kGeometry, params);
  global.addSensor("s");
  EXPECT_FALSE(global.setMessage("s", {101, 0}, 1.0f));
  EXPECT_TRUE(global.setMessage("s", {100, -100}, 1.0f));
  MapPatch patch;
  patch.box = CellBox::of({99, 0}, {101, 0});
  patch.message_log_ratio.assign(3, 1.0f);
  EXPECT_FALSE(global.applyPatch("s", patch));
  EXPECT_THROW(global.setPrior({0, 1000}, 0.7), std::invalid_argument);
  EXPECT_LE(global.bounds().max.x, 127);  // storage stayed within the chunk of (100, -100)
}

TEST(GlobalMap, RejectsBadParameters) {
  GlobalMapParams p;
  p.occupied_threshold = 0.3;  // below the free threshold
  EXPECT_THROW(GlobalMap(kGeometry, p), std::invalid_argument);
  p = GlobalMapParams{};
  p.default_prior = 1.0;
  EXPECT_THROW(GlobalMap(kGeometry, p), std::invalid_argument);
  GlobalMap ok(kGeometry, GlobalMapParams{});
  EXPECT_THROW(ok.setPrior({0, 0}, 1.2), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
