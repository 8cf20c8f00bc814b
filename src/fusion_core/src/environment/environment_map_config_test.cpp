#include "fusion_core/environment/environment_map_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fusion_core::environment {
namespace {

TEST(EnvironmentMapConfig, VersionedFileHasTheThesisDefaults) {
  const EnvironmentMapConfig c = loadEnvironmentMapConfig(defaultEnvironmentMapConfigPath());
  EXPECT_DOUBLE_EQ(c.grid.resolution, 0.10);
  EXPECT_EQ(c.grid.growth_chunk_cells, 64);
  EXPECT_EQ(c.grid.maxExtentCells(), 10000);
  EXPECT_NEAR(c.sonar.field_of_view, 25.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.sonar.min_range, 0.30);
  EXPECT_DOUBLE_EQ(c.sonar.max_range, 5.0);
  EXPECT_NEAR(c.vision.field_of_view, 45.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.prior_map.occupied, 0.8);
  EXPECT_FALSE(c.prior_map.unknown.has_value());
  EXPECT_EQ(c.export_mode, OccupancyExportMode::kTrinary);  // what costmap_2d and amcl read
  // Combined with issue 6a's models: thresholds, forgetting and likelihoods come from there.
  const EnvironmentModels models = loadEnvironmentModels(defaultEnvironmentModelsPath());
  const GlobalMapParams g = c.globalParams(models);
  EXPECT_DOUBLE_EQ(g.occupied_threshold, 0.64);
  EXPECT_DOUBLE_EQ(g.default_prior, 0.5);
  EXPECT_NO_THROW(GlobalMap(c.grid.geometry(), g));
  const SensorSettings& ring = models.sensor("sonar_ring");
  const LocalMapParams l = c.localParams(models, ring);
  EXPECT_DOUBLE_EQ(l.forgetting.time_constant, ring.forgetting.time_constant);
  EXPECT_NO_THROW(LocalMap(c.grid.geometry(), l));
  SonarEvidence sonar = c.sonarEvidence(ring);
  EXPECT_DOUBLE_EQ(sonar.params().occupied.occupied, 0.7);
  EXPECT_DOUBLE_EQ(sonar.params().free.free, 0.7);
  // The tabulated reliability is the sonar model's.
  const Reliability near = sonar.reliability().at(1.0f, 0.0f).value();
  EXPECT_NEAR(near.hit, ring.model->reliability(1.0, 0.0).hit, 0.01);
  const RangeReading r = c.sonarReading(2.0, {0, 0, 0});
  EXPECT_EQ(r.max_range, 5.0);
  EXPECT_FALSE(sonar.cells(c.grid.geometry(), r).empty());
}

TEST(EnvironmentMapConfig, ReportsTheOffendingKey) {
  auto expectError = [](const std::string& yaml, const std::string& fragment) {
    try {
      parseEnvironmentMapConfig(yaml);
      ADD_FAILURE() << "no error for: " << yaml;
    } catch (const MapConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("grid: {resolution: 0}", "grid.resolution");
  expectError("grid: {resolution: abc}", "grid.resolution");
  expectError("grid: {origin: [1]}", "grid.origin");
  expectError("grid: {growth_chunk_cells: 0}", "grid.growth_chunk_cells");
  expectError("grid: {max_extent: -5}", "grid.max_extent");
  expectError("grid: {resolutoin: 0.1}", "unknown key");
  expectError("sonar: {min_range: 2, max_range: 1}", "sonar.max_range");
  expectError("vision: {field_of_view: 400}", "vision.field_of_view");
  expectError("sonar: {arc_thickness: -1}", "sonar.arc_thickness");
  expectError("map: {export_mode: fancy}", "map.export_mode");
  expectError("map: {free_threshold: 1.5}", "map.free_threshold");
  expectError("prior_map: {occupied: 1.0}", "prior_map.occupied");
  expectError("octomap: {z: .nan}", "octomap.z");
  expectError("grids: {}", "unknown section");
  expectError("[1, 2]", "top level");
  EXPECT_THROW(loadEnvironmentMapConfig("/nonexistent.yaml"), MapConfigError);
  const EnvironmentMapConfig c =
      parseEnvironmentMapConfig("prior_map: {unknown: 0.5}\nmap: {export_mode: scale}");
  ASSERT_TRUE(c.prior_map.unknown.has_value());
  EXPECT_DOUBLE_EQ(*c.prior_map.unknown, 0.5);
  EXPECT_EQ(c.export_mode, OccupancyExportMode::kScale);
  EXPECT_EQ(parseEnvironmentMapConfig("{}").export_mode, OccupancyExportMode::kTrinary);
  EXPECT_EQ(parseEnvironmentMapConfig("map: {export_mode: probability}").export_mode,
            OccupancyExportMode::kProbability);
}

}  // namespace
}  // namespace fusion_core::environment
