#include "fusion_core/environment/map_server_io.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

namespace fusion_core::environment {
namespace {

class MapServerIo : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/fusion_map_io_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << text;
  }
  std::string dir_;
};

TEST_F(MapServerIo, RoundTripKeepsOccupiedFreeUnknownAndGeometry) {
  OccupancyRaster raster;
  raster.resolution = 0.1;
  raster.origin_x = -3.2;
  raster.origin_y = 1.5;
  raster.width = 37;
  raster.height = 23;
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> value(-1, 100);
  for (int i = 0; i < raster.width * raster.height; ++i) {
    raster.data.push_back(static_cast<std::int8_t>(value(rng)));
  }
  writeMapServerMap(raster, dir_ + "/map.yaml");
  const OccupancyRaster back = readMapServerMap(dir_ + "/map.yaml");
  EXPECT_EQ(back.width, raster.width);
  EXPECT_EQ(back.height, raster.height);
  EXPECT_DOUBLE_EQ(back.resolution, 0.1);
  EXPECT_DOUBLE_EQ(back.origin_x, -3.2);
  EXPECT_DOUBLE_EQ(back.origin_y, 1.5);
  int occupied = 0;
  for (int row = 0; row < raster.height; ++row) {
    for (int column = 0; column < raster.width; ++column) {
      const int v = raster.at(column, row);
      const int expected = v >= 64 ? 100 : (v >= 0 && v <= 36 ? 0 : -1);
      occupied += expected == 100;
      ASSERT_EQ(back.at(column, row), expected) << column << "," << row << " value " << v;
    }
  }
  EXPECT_GT(occupied, 100);
}

TEST_F(MapServerIo, ReadsP2AndP5WithMapServerConventions) {
  // 3 x 2 image, top row first: black, white, grey / white, black, mid.
  write("a.pgm", "P2\n# comment\n3 2\n255\n0 254 205\n254 0 128\n");
  write("a.yaml",
        "image: a.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyRaster a = readMapServerMap(dir_ + "/a.yaml");
  ASSERT_EQ(a.width, 3);
  ASSERT_EQ(a.height, 2);
  // Map row 0 = image bottom row.
  EXPECT_EQ(a.at(0, 1), 100);
  EXPECT_EQ(a.at(1, 1), 0);
  EXPECT_EQ(a.at(2, 1), -1);
  EXPECT_EQ(a.at(0, 0), 0);
  EXPECT_EQ(a.at(1, 0), 100);
  EXPECT_EQ(a.at(2, 0), -1);  // p = 0.498: between the thresholds
  // The same as P5, negated: black is free.
  write("b.pgm", std::string("P5\n3 2\n255\n") + std::string("\x00\xfe\xcd\xfe\x00\x80", 6));
  write("b.yaml",
        "image: b.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyRaster b = readMapServerMap(dir_ + "/b.yaml");
  EXPECT_EQ(b.at(0, 1), 0);
  EXPECT_EQ(b.at(1, 1), 100);
  EXPECT_EQ(b.at(2, 0), -1);
}

TEST_F(MapServerIo, ClearErrors) {
  auto expectError = [&](const std::string& yaml, const std::string& fragment) {
    write("e.yaml", yaml);
    try {
      readMapServerMap(dir_ + "/e.yaml");
      ADD_FAILURE() << "no error for: " << yaml;
    } catch (const MapIoError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  write("ok.pgm", "P2\n1 1\n255\n0\n");
  const std::string tail = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  expectError("resolution: 0.1\norigin: [0, 0, 0]\n" + tail, "missing key 'image'");
  expectError("image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + tail, "cannot open");
  expectError("image: ok.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + tail, "resolution");
  expectError("image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n" + tail, "rotated");
  expectError("image: ok.pgm\nresolution: 0.1\norigin: [0, 0]\n" + tail, "origin");
  write("bad.pgm", "P6\n1 1\n255\nabc");
  expectError("image: bad.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + tail, "not a PGM");
  write("short.pgm", "P5\n4 4\n255\nab");
  expectError("image: short.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n" + tail, "truncated");
  EXPECT_THROW(readMapServerMap(dir_ + "/missing.yaml"), MapIoError);
  EXPECT_THROW(writeMapServerMap(OccupancyRaster{}, dir_ + "/x.yaml"), MapIoError);
}

}  // namespace
}  // namespace fusion_core::environment
