#include "fusion_core/environment/map_server_io.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

namespace fusion_core::environment {
namespace {

// map_server's (and map_saver's) thresholds.
const std::string kThresholds = "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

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

TEST(MapServerValue, TrinaryAndScaleAsMapServer) {
  MapServerInterpretation trinary;  // map_server's defaults 0.65 / 0.196
  EXPECT_EQ(mapServerValue(0.66, trinary), 100);
  EXPECT_EQ(mapServerValue(0.65, trinary), -1);  // strictly above occupied_thresh only
  EXPECT_EQ(mapServerValue(0.196, trinary), -1);
  EXPECT_EQ(mapServerValue(0.19, trinary), 0);
  EXPECT_EQ(mapServerValue(0.5, trinary), -1);
  MapServerInterpretation scale{MapServerMode::kScale, 0.64, 0.36};
  EXPECT_EQ(mapServerValue(0.9, scale), 100);
  EXPECT_EQ(mapServerValue(0.1, scale), 0);
  EXPECT_EQ(mapServerValue(0.36, scale), 0);   // 99 * 0
  EXPECT_EQ(mapServerValue(0.64, scale), 99);  // 99 * 1
  EXPECT_EQ(mapServerValue(0.5, scale), 49);   // 49.5 truncated
  EXPECT_EQ(mapServerValue(0.5, scale, /*transparent=*/true), -1);
  EXPECT_EQ(parseMapServerMode("scale"), MapServerMode::kScale);
  EXPECT_EQ(parseMapServerMode("trinary"), MapServerMode::kTrinary);
  EXPECT_THROW(parseMapServerMode("raw"), std::invalid_argument);
  EXPECT_THROW((MapServerInterpretation{MapServerMode::kScale, 0.3, 0.4}.validate()),
               std::invalid_argument);
}

TEST_F(MapServerIo, ReadsPngInScaleModeWithAlphaAndNegate) {
  // 4 x 1, grey + alpha: black, white, mid grey, mid grey transparent.
  cv::Mat image(1, 4, CV_8UC4);
  image.at<cv::Vec4b>(0, 0) = cv::Vec4b(0, 0, 0, 255);
  image.at<cv::Vec4b>(0, 1) = cv::Vec4b(255, 255, 255, 255);
  image.at<cv::Vec4b>(0, 2) = cv::Vec4b(128, 128, 128, 255);
  image.at<cv::Vec4b>(0, 3) = cv::Vec4b(128, 128, 128, 0);
  ASSERT_TRUE(cv::imwrite(dir_ + "/s.png", image));
  const std::string geometry = "image: s.png\nresolution: 0.1\norigin: [0, 0, 0]\n";
  write("scale.yaml", geometry + "mode: scale\n" + kThresholds);
  const OccupancyRaster scale = readMapServerMap(dir_ + "/scale.yaml");
  ASSERT_EQ(scale.width, 4);
  EXPECT_EQ(scale.at(0, 0), 100);
  EXPECT_EQ(scale.at(1, 0), 0);
  // occ = 127 / 255 = 0.498: 99 (0.498 - 0.196) / (0.65 - 0.196) = 65.9 -> 65
  EXPECT_EQ(scale.at(2, 0), 65);
  EXPECT_EQ(scale.at(3, 0), -1);  // transparent
  write("negate.yaml", geometry + "mode: scale\nnegate: 1\n" + kThresholds);
  const OccupancyRaster negated = readMapServerMap(dir_ + "/negate.yaml");
  EXPECT_EQ(negated.at(0, 0), 0);
  EXPECT_EQ(negated.at(1, 0), 100);
  // Trinary (the default mode) averages alpha in, as map_server: (0 + 0 + 0 + 255) / 4 = 63.75
  // -> occ 0.75 > 0.65 for the black pixel; the transparent grey (96) -> occ 0.62 -> unknown.
  write("trinary.yaml", geometry + kThresholds);
  const OccupancyRaster trinary = readMapServerMap(dir_ + "/trinary.yaml");
  EXPECT_EQ(trinary.at(0, 0), 100);
  EXPECT_EQ(trinary.at(1, 0), 0);
  EXPECT_EQ(trinary.at(2, 0), -1);
  EXPECT_EQ(trinary.at(3, 0), -1);
  // An RGB PNG without alpha: the colour channels' mean.
  cv::Mat rgb(1, 2, CV_8UC3);
  rgb.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 30, 0);       // mean 10 -> occupied
  rgb.at<cv::Vec3b>(0, 1) = cv::Vec3b(255, 240, 255);  // mean 250 -> free
  ASSERT_TRUE(cv::imwrite(dir_ + "/rgb.png", rgb));
  write("rgb.yaml", "image: rgb.png\nresolution: 0.1\norigin: [0, 0, 0]\n" + kThresholds);
  const OccupancyRaster colour = readMapServerMap(dir_ + "/rgb.yaml");
  EXPECT_EQ(colour.at(0, 0), 100);
  EXPECT_EQ(colour.at(1, 0), 0);
}

TEST_F(MapServerIo, ScaleMapKeepsTheProbabilities) {
  OccupancyRaster raster;
  raster.resolution = 0.05;
  raster.origin_x = 1.0;
  raster.origin_y = -2.0;
  raster.width = 102;
  raster.height = 3;
  for (int row = 0; row < raster.height; ++row) {
    for (int v = -1; v <= 100; ++v) raster.data.push_back(static_cast<std::int8_t>(v));
  }
  const MapServerInterpretation how{MapServerMode::kScale, 0.64, 0.36};
  writeMapServerScaleMap(raster, dir_ + "/p.yaml", how);
  // The image keeps each value (grey = 255 (1 - v / 100)), alpha 0 where unknown.
  const cv::Mat image = cv::imread(dir_ + "/p.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.channels(), 4);
  for (int v = 0; v <= 100; ++v) {
    const cv::Vec4b px = image.at<cv::Vec4b>(0, v + 1);
    EXPECT_NEAR((255 - px[0]) / 2.55, v, 0.2) << v;
    EXPECT_EQ(px[3], 255);
  }
  EXPECT_EQ(image.at<cv::Vec4b>(0, 0)[3], 0);
  // map_server reads it back as the scale map of the beliefs v / 100.
  const OccupancyRaster back = readMapServerMap(dir_ + "/p.yaml");
  ASSERT_EQ(back.width, raster.width);
  ASSERT_EQ(back.height, raster.height);
  EXPECT_DOUBLE_EQ(back.origin_x, 1.0);
  EXPECT_DOUBLE_EQ(back.origin_y, -2.0);
  EXPECT_EQ(back.at(0, 1), -1);
  for (int v = 0; v <= 100; ++v) {
    const int expected = mapServerValue(v / 100.0, how);
    // 8-bit grey: one grey level (1/255) may move a value by one.
    EXPECT_NEAR(back.at(v + 1, 1), expected, v > 35 && v < 65 ? 1 : 0) << v;
  }
  EXPECT_THROW(writeMapServerScaleMap(raster, "/nonexistent_dir/p.yaml", how), MapIoError);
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
  expectError("image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n" + tail, "mode");
  write("text.png", "not an image");
  expectError("image: text.png\nresolution: 0.1\norigin: [0, 0, 0]\n" + tail, "decode");
  cv::Mat deep(2, 2, CV_16UC1, cv::Scalar(0));
  ASSERT_TRUE(cv::imwrite(dir_ + "/deep.png", deep));
  expectError("image: deep.png\nresolution: 0.1\norigin: [0, 0, 0]\n" + tail, "8-bit");
  EXPECT_THROW(readMapServerMap(dir_ + "/missing.yaml"), MapIoError);
  EXPECT_THROW(writeMapServerMap(OccupancyRaster{}, dir_ + "/x.yaml"), MapIoError);
}

}  // namespace
}  // namespace fusion_core::environment
