#include "fusion_nodes/environment_conversions.h"

#include <fusion_core/environment/octomap_output.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fusion_nodes {

namespace env = fusion_core::environment;

std::size_t appendPatch(const env::MapPatch& patch, fusion_msgs::CellEvidence& msg) {
  if (patch.empty() || !patch.consistent()) return 0;
  std::size_t added = 0;
  std::size_t k = 0;
  for (std::int32_t y = patch.box.min.y; y <= patch.box.max.y; ++y) {
    for (std::int32_t x = patch.box.min.x; x <= patch.box.max.x; ++x, ++k) {
      const float v = patch.message_log_ratio[k];
      if (std::isnan(v)) continue;
      msg.cell_x.push_back(x);
      msg.cell_y.push_back(y);
      msg.log_ratio.push_back(v);
      ++added;
    }
  }
  return added;
}

bool toPatch(const fusion_msgs::CellEvidence& msg, env::MapPatch& patch, std::string& error) {
  const std::size_t n = msg.cell_x.size();
  if (msg.cell_y.size() != n || msg.log_ratio.size() != n) {
    error = "cell_x, cell_y and log_ratio differ in length";
    return false;
  }
  env::CellBox box;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(msg.log_ratio[i])) {
      error = "non-finite log_ratio";
      return false;
    }
    box.include(env::CellIndex{msg.cell_x[i], msg.cell_y[i]});
  }
  // A sparse message spread over a huge box would allocate without bound: refuse it.
  constexpr std::int64_t kMaxPatchCells = 16 * 1024 * 1024;
  if (box.cellCount() > kMaxPatchCells) {
    error = "cells spread over more than 16 M cells";
    return false;
  }
  patch.box = box;
  patch.message_log_ratio.assign(static_cast<std::size_t>(box.cellCount()),
                                 env::MapPatch::kNoMessage);
  const std::size_t width = static_cast<std::size_t>(box.width());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t offset = static_cast<std::size_t>(msg.cell_y[i] - box.min.y) * width +
                               static_cast<std::size_t>(msg.cell_x[i] - box.min.x);
    patch.message_log_ratio[offset] = msg.log_ratio[i];
  }
  return true;
}

void toOccupancyGrid(const env::OccupancyRaster& raster, const std::string& frame_id,
                     const ros::Time& stamp, nav_msgs::OccupancyGrid& grid) {
  grid.header.frame_id = frame_id;
  grid.header.stamp = stamp;
  grid.info.map_load_time = stamp;
  grid.info.resolution = static_cast<float>(raster.resolution);
  grid.info.width = static_cast<std::uint32_t>(std::max(0, raster.width));
  grid.info.height = static_cast<std::uint32_t>(std::max(0, raster.height));
  grid.info.origin.position.x = raster.origin_x;
  grid.info.origin.position.y = raster.origin_y;
  grid.info.origin.position.z = 0.0;
  grid.info.origin.orientation.x = 0.0;
  grid.info.origin.orientation.y = 0.0;
  grid.info.origin.orientation.z = 0.0;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(raster.data.begin(), raster.data.end());
}

bool toOccupancyGridUpdate(const env::OccupancyRaster& part, const nav_msgs::OccupancyGrid& full,
                           const env::CellIndex& full_first_cell,
                           map_msgs::OccupancyGridUpdate& update) {
  const std::int64_t dx = std::int64_t{part.first_cell.x} - full_first_cell.x;
  const std::int64_t dy = std::int64_t{part.first_cell.y} - full_first_cell.y;
  if (dx < 0 || dy < 0 || part.width <= 0 || part.height <= 0 ||
      dx + part.width > static_cast<std::int64_t>(full.info.width) ||
      dy + part.height > static_cast<std::int64_t>(full.info.height)) {
    return false;
  }
  update.header = full.header;
  update.x = static_cast<std::int32_t>(dx);
  update.y = static_cast<std::int32_t>(dy);
  update.width = static_cast<std::uint32_t>(part.width);
  update.height = static_cast<std::uint32_t>(part.height);
  update.data.assign(part.data.begin(), part.data.end());
  return true;
}

void toOctomapMsg(const env::OctomapPayload& payload, const std::string& frame_id,
                  const ros::Time& stamp, octomap_msgs::Octomap& msg) {
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.binary = payload.binary;
  msg.id = payload.id;
  msg.resolution = payload.resolution;
  msg.data.assign(payload.data.begin(), payload.data.end());
}

bool depthImageToScan(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      int rows, int beams, DepthScan& scan, std::string& error) {
  if (image.encoding != "32FC1") {
    error = "depth encoding '" + image.encoding + "', expected 32FC1";
    return false;
  }
  if (image.width == 0 || image.height == 0 || image.width != info.width ||
      image.height != info.height) {
    error = "image and camera_info sizes differ";
    return false;
  }
  if (image.step < image.width * sizeof(float) ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    error = "image data shorter than its step and size";
    return false;
  }
  const double fx = info.K[0];
  const double cx = info.K[2];
  if (!(fx > 0.0) || !std::isfinite(cx)) {
    error = "camera_info has no focal length";
    return false;
  }
  if (rows < 1 || rows > static_cast<int>(image.height) || beams < 2 ||
      beams > static_cast<int>(image.width)) {
    error = "rows or beams out of the image";
    return false;
  }
  // Bearing of the pixel column edges: the field of view the columns span.
  const double left = std::atan2(cx, fx);                  // bearing of u = 0
  const double right = -std::atan2(image.width - cx, fx);  // bearing of u = width
  scan.angle_increment = (right - left) / beams;           // negative: left to right
  scan.angle_min = left + 0.5 * scan.angle_increment;
  scan.ranges.assign(static_cast<std::size_t>(beams), std::numeric_limits<float>::infinity());
  const int first_row = static_cast<int>(image.height) / 2 - rows / 2;
  for (int b = 0; b < beams; ++b) {
    const double bearing = scan.angle_min + b * scan.angle_increment;
    // Column whose centre is nearest to the bearing (x right = -bearing).
    int u = static_cast<int>(std::floor(cx - fx * std::tan(bearing)));
    u = std::clamp(u, 0, static_cast<int>(image.width) - 1);
    const double x_over_z = (u + 0.5 - cx) / fx;
    float best = std::numeric_limits<float>::infinity();
    for (int r = first_row; r < first_row + rows; ++r) {
      float z;
      std::memcpy(&z, &image.data[static_cast<std::size_t>(r) * image.step + u * sizeof(float)],
                  sizeof(float));
      if (image.is_bigendian) {
        std::uint32_t bits;
        std::memcpy(&bits, &z, sizeof(bits));
        bits = __builtin_bswap32(bits);
        std::memcpy(&z, &bits, sizeof(bits));
      }
      if (std::isfinite(z) && z > 0.0f) {
        const float range = static_cast<float>(z * std::sqrt(1.0 + x_over_z * x_over_z));
        best = std::min(best, range);
      }
    }
    scan.ranges[static_cast<std::size_t>(b)] = best;
  }
  return true;
}

PlanarPose planarPoseOf(const tf2::Transform& map_from_sensor, const tf2::Vector3& axis) {
  PlanarPose pose;
  pose.x = map_from_sensor.getOrigin().x();
  pose.y = map_from_sensor.getOrigin().y();
  const tf2::Vector3 direction = tf2::quatRotate(map_from_sensor.getRotation(), axis);
  pose.yaw = std::atan2(direction.y(), direction.x());
  return pose;
}

}  // namespace fusion_nodes
