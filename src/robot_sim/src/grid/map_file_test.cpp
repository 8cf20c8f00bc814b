#include "robot_sim/grid/map_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace robot_sim {
namespace {

// The PGM and YAML parsing itself is fusion_core's (map_server_io_test.cpp); these tests check
// what the simulator makes of it: cell states, rows and geometry.
class MapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/robot_sim_map_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { (void)std::system(("rm -rf " + dir_).c_str()); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << text;
  }
  std::string dir_;
};

TEST_F(MapFile, ReadsMapServerMapsWithTheFirstRowAtTheTop) {
  // Top row: occupied, free, unknown; bottom row: free, free, occupied.
  write("m.pgm",
        std::string("P5\n3 2\n255\n") + '\x00' + '\xfe' + '\xcd' + '\xfe' + '\xfe' + '\x00');
  write("m.yaml",
        "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = loadMapYaml(dir_ + "/m.yaml");
  EXPECT_EQ(g.geometry().width(), 3);
  EXPECT_EQ(g.geometry().height(), 2);
  EXPECT_DOUBLE_EQ(g.geometry().resolution(), 0.5);
  EXPECT_EQ(g.at({0, 1}), CellState::kOccupied);  // top-left pixel = highest row
  EXPECT_EQ(g.at({1, 1}), CellState::kFree);
  EXPECT_EQ(g.at({2, 1}), CellState::kUnknown);
  EXPECT_EQ(g.at({0, 0}), CellState::kFree);
  EXPECT_EQ(g.at({2, 0}), CellState::kOccupied);
  EXPECT_EQ(g.geometry().cellAt({1.1, 2.9}), (CellIndex{0, 1}));
  EXPECT_EQ(g.count(CellState::kOccupied), 2u);
}

TEST_F(MapFile, NegateAndAsciiPgm) {
  write("a.pgm", "P2\n# comment\n2 1\n255\n0 255\n");
  write("a.yaml",
        "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid g = loadMapYaml(dir_ + "/a.yaml");
  EXPECT_EQ(g.at({0, 0}), CellState::kFree);
  EXPECT_EQ(g.at({1, 0}), CellState::kOccupied);
}

TEST_F(MapFile, RejectsBadFilesWithTheirName) {
  write("bad.yaml",
        "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  try {
    loadMapYaml(dir_ + "/bad.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nothere.pgm"), std::string::npos);
  }
  write("nores.yaml", "image: x.pgm\norigin: [0, 0, 0]\n");
  EXPECT_THROW(loadMapYaml(dir_ + "/nores.yaml"), std::runtime_error);
  write("rot.yaml",
        "image: x.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_THROW(loadMapYaml(dir_ + "/rot.yaml"), std::runtime_error);
}

}  // namespace
}  // namespace robot_sim
