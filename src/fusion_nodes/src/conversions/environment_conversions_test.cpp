#include "fusion_nodes/environment_conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace fusion_nodes {
namespace {

namespace env = fusion_core::environment;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(EnvironmentConversions, PatchRoundTripKeepsOnlyCellsWithMessages) {
  env::MapPatch patch;
  patch.box = env::CellBox::of({-2, 5}, {0, 6});  // 3 x 2
  patch.message_log_ratio = {0.5f, kNaN, -1.0f, kNaN, 2.0f, kNaN};
  fusion_msgs::CellEvidence msg;
  EXPECT_EQ(appendPatch(patch, msg), 3u);
  EXPECT_EQ(msg.cell_x, (std::vector<std::int32_t>{-2, 0, -1}));
  EXPECT_EQ(msg.cell_y, (std::vector<std::int32_t>{5, 5, 6}));
  EXPECT_EQ(msg.log_ratio, (std::vector<float>{0.5f, -1.0f, 2.0f}));

  env::MapPatch back;
  std::string error;
  ASSERT_TRUE(toPatch(msg, back, error)) << error;
  EXPECT_EQ(back.box, env::CellBox::of({-2, 5}, {0, 6}));
  EXPECT_FLOAT_EQ(back.at({-2, 5}), 0.5f);
  EXPECT_FLOAT_EQ(back.at({0, 5}), -1.0f);
  EXPECT_FLOAT_EQ(back.at({-1, 6}), 2.0f);
  EXPECT_TRUE(std::isnan(back.at({-1, 5})));
}

TEST(EnvironmentConversions, BadEvidenceIsRejectedWithAReason) {
  fusion_msgs::CellEvidence msg;
  msg.cell_x = {1, 2};
  msg.cell_y = {1};
  msg.log_ratio = {0.1f, 0.2f};
  env::MapPatch patch;
  std::string error;
  EXPECT_FALSE(toPatch(msg, patch, error));
  EXPECT_NE(error.find("length"), std::string::npos);

  msg.cell_y = {1, 2};
  msg.log_ratio = {0.1f, std::numeric_limits<float>::infinity()};
  EXPECT_FALSE(toPatch(msg, patch, error));
  EXPECT_NE(error.find("finite"), std::string::npos);

  msg.log_ratio = {0.1f, 0.2f};
  msg.cell_x = {-1000000000, 1000000000};
  EXPECT_FALSE(toPatch(msg, patch, error));

  fusion_msgs::CellEvidence empty;
  EXPECT_TRUE(toPatch(empty, patch, error));
  EXPECT_TRUE(patch.empty());
}

TEST(EnvironmentConversions, RasterToGridAndUpdateOffsets) {
  env::OccupancyRaster full;
  full.resolution = 0.1;
  full.origin_x = -6.4;
  full.origin_y = 0.0;
  full.width = 4;
  full.height = 3;
  full.first_cell = {-64, 0};
  full.data = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, -1};
  nav_msgs::OccupancyGrid grid;
  toOccupancyGrid(full, "map", ros::Time(3.0), grid);
  EXPECT_EQ(grid.header.frame_id, "map");
  EXPECT_EQ(grid.info.width, 4u);
  EXPECT_EQ(grid.info.height, 3u);
  EXPECT_FLOAT_EQ(grid.info.resolution, 0.1f);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.x, -6.4);
  EXPECT_DOUBLE_EQ(grid.info.origin.orientation.w, 1.0);
  EXPECT_EQ(grid.data[11], -1);

  env::OccupancyRaster part;
  part.width = 2;
  part.height = 1;
  part.first_cell = {-62, 2};
  part.data = {50, 60};
  map_msgs::OccupancyGridUpdate update;
  ASSERT_TRUE(toOccupancyGridUpdate(part, grid, full.first_cell, update));
  EXPECT_EQ(update.x, 2);
  EXPECT_EQ(update.y, 2);
  EXPECT_EQ(update.width, 2u);
  EXPECT_EQ(update.height, 1u);
  EXPECT_EQ(update.data, (std::vector<std::int8_t>{50, 60}));

  part.first_cell = {-61, 2};  // would stick out of the full map
  EXPECT_FALSE(toOccupancyGridUpdate(part, grid, full.first_cell, update));
  part.first_cell = {-65, 0};
  EXPECT_FALSE(toOccupancyGridUpdate(part, grid, full.first_cell, update));
}

sensor_msgs::Image depthImage(int width, int height, float depth) {
  sensor_msgs::Image image;
  image.encoding = "32FC1";
  image.width = width;
  image.height = height;
  image.step = width * sizeof(float);
  image.data.resize(image.step * height);
  for (int i = 0; i < width * height; ++i) {
    std::memcpy(&image.data[i * sizeof(float)], &depth, sizeof(float));
  }
  return image;
}

sensor_msgs::CameraInfo cameraInfo(int width, int height, double fov) {
  sensor_msgs::CameraInfo info;
  info.width = width;
  info.height = height;
  const double f = (width / 2.0) / std::tan(fov / 2.0);
  info.K = {f, 0, width / 2.0, 0, f, height / 2.0, 0, 0, 1};
  return info;
}

TEST(EnvironmentConversions, DepthOfAWallFacingTheCameraGivesPlanarRanges) {
  const int w = 320, h = 240;
  const double fov = 45.0 * M_PI / 180.0;
  const auto image = depthImage(w, h, 2.0f);  // a plane 2 m ahead
  DepthScan scan;
  std::string error;
  ASSERT_TRUE(depthImageToScan(image, cameraInfo(w, h, fov), 5, 80, scan, error)) << error;
  ASSERT_EQ(scan.ranges.size(), 80u);
  // Left to right: bearings fall, spanning the field of view.
  EXPECT_NEAR(scan.angle_min, fov / 2 - fov / 160, 1e-9);
  EXPECT_NEAR(scan.angle_increment, -fov / 80, 1e-9);
  for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
    const double bearing = scan.angle_min + b * scan.angle_increment;
    // The range of the chosen column: within one pixel's angle of the plane's 2 / cos(bearing).
    EXPECT_NEAR(scan.ranges[b], 2.0 / std::cos(bearing), 0.01) << b;
  }
}

TEST(EnvironmentConversions, DepthNaNIsNoEchoAndNearestRowWins) {
  const int w = 40, h = 20;
  auto image = depthImage(w, h, std::numeric_limits<float>::quiet_NaN());
  const float near = 1.5f;
  // One row of the central band sees something at column 0 only.
  std::memcpy(&image.data[(h / 2) * image.step + 0], &near, sizeof(float));
  DepthScan scan;
  std::string error;
  ASSERT_TRUE(depthImageToScan(image, cameraInfo(w, h, 1.0), 3, 40, scan, error)) << error;
  EXPECT_TRUE(std::isfinite(scan.ranges.front()));
  EXPECT_GT(scan.ranges.front(), near);  // off-axis: longer than the depth
  for (std::size_t b = 1; b < scan.ranges.size(); ++b) EXPECT_TRUE(std::isinf(scan.ranges[b]));
}

TEST(EnvironmentConversions, BadDepthImagesAreRejected) {
  DepthScan scan;
  std::string error;
  auto image = depthImage(40, 20, 1.0f);
  image.encoding = "8UC1";
  EXPECT_FALSE(depthImageToScan(image, cameraInfo(40, 20, 1.0), 3, 20, scan, error));
  image = depthImage(40, 20, 1.0f);
  EXPECT_FALSE(depthImageToScan(image, cameraInfo(41, 20, 1.0), 3, 20, scan, error));
  auto info = cameraInfo(40, 20, 1.0);
  info.K[0] = 0.0;
  EXPECT_FALSE(depthImageToScan(image, info, 3, 20, scan, error));
  EXPECT_FALSE(depthImageToScan(image, cameraInfo(40, 20, 1.0), 0, 20, scan, error));
  EXPECT_FALSE(depthImageToScan(image, cameraInfo(40, 20, 1.0), 3, 41, scan, error));
  image.data.resize(10);
  EXPECT_FALSE(depthImageToScan(image, cameraInfo(40, 20, 1.0), 3, 20, scan, error));
}

// The same wall in a 16UC1 image (millimetres, 0 = nothing seen) gives the 32FC1 ranges.
TEST(EnvironmentConversions, DepthInMillimetresEqualsDepthInMetres) {
  const int w = 160, h = 40;
  const double fov = 45.0 * M_PI / 180.0;
  const auto metres = depthImage(w, h, 2.0f);
  sensor_msgs::Image mm;
  mm.encoding = "16UC1";
  mm.width = w;
  mm.height = h;
  mm.step = w * sizeof(std::uint16_t);
  mm.data.resize(mm.step * h);
  for (int i = 0; i < w * h; ++i) {
    const std::uint16_t v = (i % w) < w / 4 ? 0 : 2000;  // the left quarter sees nothing
    std::memcpy(&mm.data[i * sizeof(v)], &v, sizeof(v));
  }
  DepthScan a, b;
  std::string error;
  ASSERT_TRUE(depthImageToScan(metres, cameraInfo(w, h, fov), 5, 40, a, error)) << error;
  ASSERT_TRUE(depthImageToScan(mm, cameraInfo(w, h, fov), 5, 40, b, error)) << error;
  ASSERT_EQ(a.ranges.size(), b.ranges.size());
  EXPECT_EQ(a.angle_min, b.angle_min);
  for (std::size_t i = 0; i < a.ranges.size(); ++i) {
    if (i < a.ranges.size() / 4) {
      EXPECT_TRUE(std::isinf(b.ranges[i])) << i;  // left: bearings from +fov/2 down
    } else {
      EXPECT_NEAR(b.ranges[i], a.ranges[i], 1e-4) << i;
    }
  }
  // Big-endian data is read as such.
  sensor_msgs::Image swapped = mm;
  swapped.is_bigendian = true;
  for (std::size_t i = 0; i + 1 < swapped.data.size(); i += 2) {
    std::swap(swapped.data[i], swapped.data[i + 1]);
  }
  DepthScan c;
  ASSERT_TRUE(depthImageToScan(swapped, cameraInfo(w, h, fov), 5, 40, c, error)) << error;
  EXPECT_EQ(c.ranges, b.ranges);
}

TEST(EnvironmentConversions, LaserScanKeepsItsBearingsAndLimits) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = -1.0f;
  msg.angle_increment = 0.5f;
  msg.range_min = 0.1f;
  msg.range_max = 20.0f;
  msg.ranges = {1.0f, std::numeric_limits<float>::infinity(), kNaN, 3.0f, 0.05f};
  PlanarScan scan;
  std::string error;
  ASSERT_TRUE(laserScanToScan(msg, scan, error)) << error;
  EXPECT_DOUBLE_EQ(scan.angle_min, -1.0);
  EXPECT_DOUBLE_EQ(scan.angle_increment, 0.5);
  EXPECT_DOUBLE_EQ(scan.range_min, 0.1f);
  EXPECT_DOUBLE_EQ(scan.range_max, 20.0);
  ASSERT_EQ(scan.ranges.size(), 5u);
  EXPECT_EQ(scan.ranges[0], 1.0f);
  EXPECT_TRUE(std::isinf(scan.ranges[1]));
  EXPECT_TRUE(std::isnan(scan.ranges[2]));  // left to the evidence, which rejects and counts it
  sensor_msgs::LaserScan bad = msg;
  bad.angle_increment = 0.0f;
  EXPECT_FALSE(laserScanToScan(bad, scan, error));
  bad = msg;
  bad.ranges.clear();
  EXPECT_FALSE(laserScanToScan(bad, scan, error));
  bad = msg;
  bad.range_max = 0.05f;
  EXPECT_FALSE(laserScanToScan(bad, scan, error));
  bad = msg;
  bad.angle_increment = 2.0f;  // 5 beams over 10 rad
  EXPECT_FALSE(laserScanToScan(bad, scan, error));
}

// A cloud of float32 x, y, z points (and a padding field), in a frame of its own.
sensor_msgs::PointCloud2 cloudOf(const std::vector<tf2::Vector3>& points) {
  sensor_msgs::PointCloud2 cloud;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = names[k];
    f.offset = 4 * k;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.point_step = 16;
  cloud.height = 1;
  cloud.width = points.size();
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_bigendian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
  cloud.data.resize(cloud.row_step);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float xyz[3] = {static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                          static_cast<float>(points[i].z())};
    std::memcpy(&cloud.data[i * cloud.point_step], xyz, sizeof(xyz));
  }
  return cloud;
}

TEST(EnvironmentConversions, PointCloudSliceKeepsTheNearestPointPerBeamBetweenHeights) {
  // The cloud frame 0.5 m above the base, turned 90 degrees left.
  tf2::Transform base_from_cloud(tf2::Quaternion(tf2::Vector3(0, 0, 1), M_PI / 2),
                                 tf2::Vector3(0.2, 0.0, 0.5));
  const std::vector<tf2::Vector3> points = {
      {2.0, 0.0, 0.0},   // ahead of the cloud frame, 0.5 m high in the base frame: kept
      {3.0, 0.0, 0.0},   // same beam, farther: the nearer wins
      {0.0, 1.0, -0.4},  // its left (base: behind... bearing +90 deg), 0.1 m high: kept
      {0.0, -1.5, 1.0},  // its right, 1.5 m high: above the slice
      {1.0, 1.0, -0.45}, {kNaN, 0.0, 0.0},  // skipped
  };
  CloudSlice slice;
  slice.min_height = 0.05;
  slice.max_height = 1.0;
  slice.beams = 36;  // 10 degrees each
  PlanarScan scan;
  std::string error;
  ASSERT_TRUE(pointCloudToScan(cloudOf(points), base_from_cloud, slice, scan, error)) << error;
  ASSERT_EQ(scan.ranges.size(), 36u);
  EXPECT_NEAR(scan.angle_increment, 10.0 * M_PI / 180.0, 1e-12);
  auto beamOf = [&](double bearing) {
    return static_cast<std::size_t>(std::floor((bearing + M_PI) / scan.angle_increment));
  };
  EXPECT_NEAR(scan.ranges[beamOf(0.0)], 2.0, 1e-5);
  EXPECT_NEAR(scan.ranges[beamOf(M_PI / 2)], 1.0, 1e-5);
  EXPECT_NEAR(scan.ranges[beamOf(M_PI / 4)], std::sqrt(2.0), 1e-5);
  int finite = 0;
  for (float r : scan.ranges) finite += std::isfinite(r) ? 1 : 0;
  EXPECT_EQ(finite, 3);  // the point above the slice and the NaN gave nothing
  // The bearing of each beam centre is that of its points.
  EXPECT_LE(std::fabs(scan.angle_min + beamOf(M_PI / 2) * scan.angle_increment - M_PI / 2),
            0.5 * scan.angle_increment);

  auto bad = cloudOf(points);
  bad.fields[2].name = "intensity";
  EXPECT_FALSE(pointCloudToScan(bad, base_from_cloud, slice, scan, error));
  bad = cloudOf(points);
  bad.data.resize(8);
  EXPECT_FALSE(pointCloudToScan(bad, base_from_cloud, slice, scan, error));
  bad = cloudOf(points);
  bad.is_bigendian = !bad.is_bigendian;
  EXPECT_FALSE(pointCloudToScan(bad, base_from_cloud, slice, scan, error));
  CloudSlice inverted = slice;
  inverted.min_height = 2.0;
  EXPECT_FALSE(pointCloudToScan(cloudOf(points), base_from_cloud, inverted, scan, error));
}

TEST(EnvironmentConversions, UpsideDownScanIsMirrored) {
  PlanarScan scan;
  scan.angle_min = -1.0;
  scan.angle_increment = 0.1;
  orientScan(tf2::Transform::getIdentity(), scan);
  EXPECT_EQ(scan.angle_min, -1.0);
  orientScan(tf2::Transform(tf2::Quaternion(tf2::Vector3(1, 0, 0), M_PI)), scan);
  EXPECT_EQ(scan.angle_min, 1.0);
  EXPECT_EQ(scan.angle_increment, -0.1);
}

TEST(EnvironmentConversions, PlanarPoseOfRangeAndOpticalAxes) {
  tf2::Transform t;
  t.setOrigin(tf2::Vector3(1.0, 2.0, 0.3));
  tf2::Quaternion q;
  q.setRPY(0, 0, 0.7);
  t.setRotation(q);
  const PlanarPose p = planarPoseOf(t, tf2::Vector3(1, 0, 0));
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, 2.0);
  EXPECT_NEAR(p.yaw, 0.7, 1e-9);

  // An optical frame (z forward, x right, y down) looking along base yaw 0.7.
  tf2::Quaternion optical;
  optical.setRPY(-M_PI / 2, 0, -M_PI / 2);
  t.setRotation(q * optical);
  EXPECT_NEAR(planarPoseOf(t, tf2::Vector3(0, 0, 1)).yaw, 0.7, 1e-9);
}

}  // namespace
}  // namespace fusion_nodes
