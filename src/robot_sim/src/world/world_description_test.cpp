#include "robot_sim/world/world_description.h"

#include <gtest/gtest.h>

#include <fstream>

#include "../testing/test_worlds.h"

namespace robot_sim {
namespace {

class ReadyWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ReadyWorld, LoadsAndIsConsistent) {
  const WorldDescription w = loadWorld(testing::sourceDir() + "/worlds/" + GetParam());
  EXPECT_EQ(w.name, GetParam());
  const GridGeometry& g = w.truth.geometry();
  EXPECT_DOUBLE_EQ(g.resolution(), 0.05);
  EXPECT_EQ(g.width(), w.prior.geometry().width());
  EXPECT_EQ(g.height(), w.prior.geometry().height());
  // Some obstacles are missing from the a-priori map, and the prior has nothing extra.
  std::size_t missing = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (w.truth.occupied({x, y}) && !w.prior.occupied({x, y})) ++missing;
      EXPECT_FALSE(w.prior.occupied({x, y}) && !w.truth.occupied({x, y}));
    }
  EXPECT_GT(missing, 50u);
  EXPECT_EQ(w.emitters.size(), 2u);
  for (const auto& e : w.emitters) EXPECT_TRUE(g.contains(g.cellAt(e.position.head<2>())));
  EXPECT_FALSE(w.moving_obstacles.empty());
  EXPECT_GE(w.route.waypoints.size(), 3u);
  for (const auto& p : w.route.waypoints) EXPECT_FALSE(w.truth.occupied(g.cellAt(p.position)));
}

INSTANTIATE_TEST_SUITE_P(Worlds, ReadyWorld,
                         ::testing::Values("lab", "lab_loop", "corridor", "hall"));

TEST(WorldDescription, ReportsTheFileAndKeyOfAProblem) {
  const std::string src = testing::sourceDir() + "/worlds/lab";
  const std::string dir = "/tmp/robot_sim_world_test";
  (void)std::system(
      ("rm -rf " + dir + " && mkdir -p " + dir + " && cp " + src + "/* " + dir).c_str());
  auto expectError = [&](const std::string& from, const std::string& to,
                         const std::string& fragment) {
    std::ifstream in(src + "/world.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir + "/world.yaml") << text;
    try {
      loadWorld(dir);
      ADD_FAILURE() << "accepted " << to;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("world.yaml"), std::string::npos) << e.what();
    }
  };
  expectError("start: {x: 1.2, y: 1.6", "start: {x: 6.0, y: 4.0", "start pose");  // the column
  expectError("mode: pingpong", "mode: zigzag", "mode");
  expectError("wall_height: 2.5", "wall_hieght: 2.5", "wall_hieght");
  expectError("speed: 0.5\n", "speed: -0.5\n", "speed");
  expectError("peak_deg: 12.0", "peak: 12.0", "peak");
  (void)std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace robot_sim
