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

namespace {

template <typename T>
T readValue(const std::uint8_t* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (swap) {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    std::reverse(bytes, bytes + sizeof(T));
    std::memcpy(&v, bytes, sizeof(T));
  }
  return v;
}

constexpr bool kHostIsBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

}  // namespace

bool depthImageToScan(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      int rows, int beams, PlanarScan& scan, std::string& error) {
  const bool metres = image.encoding == "32FC1";
  const bool millimetres = image.encoding == "16UC1" || image.encoding == "mono16";
  if (!metres && !millimetres) {
    error = "depth encoding '" + image.encoding + "', expected 32FC1 (m) or 16UC1 (mm)";
    return false;
  }
  const std::size_t pixel_bytes = metres ? sizeof(float) : sizeof(std::uint16_t);
  if (image.width == 0 || image.height == 0 || image.width != info.width ||
      image.height != info.height) {
    error = "image and camera_info sizes differ";
    return false;
  }
  if (image.step < image.width * pixel_bytes ||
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
  const bool swap = static_cast<bool>(image.is_bigendian) != kHostIsBigEndian;
  // Depth in m at a pixel; NaN where the camera saw nothing (32FC1 NaN or <= 0, 16UC1 0).
  auto depthAt = [&](int r, int u) -> float {
    const std::uint8_t* p = &image.data[static_cast<std::size_t>(r) * image.step + u * pixel_bytes];
    if (metres) return readValue<float>(p, swap);
    const std::uint16_t mm = readValue<std::uint16_t>(p, swap);
    return mm == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.001f * mm;
  };
  // Bearing of the pixel column edges: the field of view the columns span.
  const double left = std::atan2(cx, fx);                  // bearing of u = 0
  const double right = -std::atan2(image.width - cx, fx);  // bearing of u = width
  scan.angle_increment = (right - left) / beams;           // negative: left to right
  scan.angle_min = left + 0.5 * scan.angle_increment;
  scan.range_min = 0.0;
  scan.range_max = std::numeric_limits<double>::infinity();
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
      const float z = depthAt(r, u);
      if (std::isfinite(z) && z > 0.0f) {
        const float range = static_cast<float>(z * std::sqrt(1.0 + x_over_z * x_over_z));
        best = std::min(best, range);
      }
    }
    scan.ranges[static_cast<std::size_t>(b)] = best;
  }
  return true;
}

bool laserScanToScan(const sensor_msgs::LaserScan& msg, PlanarScan& scan, std::string& error) {
  const double span = std::fabs(msg.angle_increment) * static_cast<double>(msg.ranges.size());
  if (!std::isfinite(msg.angle_increment) || msg.angle_increment == 0.0f ||
      !std::isfinite(msg.angle_min)) {
    error = "angle_increment zero or not finite";
    return false;
  }
  if (msg.ranges.empty()) {
    error = "no ranges";
    return false;
  }
  if (span > 2.0 * M_PI + 1e-4) {
    error = "the beams span more than 2 pi";
    return false;
  }
  if (!(msg.range_min >= 0.0f) || !std::isfinite(msg.range_max) ||
      !(msg.range_max > msg.range_min)) {
    error = "range limits are not 0 <= range_min < range_max";
    return false;
  }
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.ranges.assign(msg.ranges.begin(), msg.ranges.end());
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  return true;
}

bool pointCloudToScan(const sensor_msgs::PointCloud2& cloud, const tf2::Transform& base_from_cloud,
                      const CloudSlice& slice, PlanarScan& scan, std::string& error) {
  if (!(slice.min_height <= slice.max_height) || slice.beams < 1 ||
      !(slice.half_span > 0.0 && slice.half_span <= M_PI)) {
    error = "slice: min_height > max_height, beams < 1 or half_span not in (0, pi]";
    return false;
  }
  const sensor_msgs::PointField* fields[3] = {nullptr, nullptr, nullptr};
  const char* names[3] = {"x", "y", "z"};
  for (const auto& f : cloud.fields) {
    for (int k = 0; k < 3; ++k) {
      if (f.name == names[k]) fields[k] = &f;
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (!fields[k] || (fields[k]->datatype != sensor_msgs::PointField::FLOAT32 &&
                       fields[k]->datatype != sensor_msgs::PointField::FLOAT64)) {
      error = std::string("no float32/float64 field ") + names[k];
      return false;
    }
    const std::size_t size = fields[k]->datatype == sensor_msgs::PointField::FLOAT32 ? 4 : 8;
    if (fields[k]->offset + size > cloud.point_step) {
      error = std::string("field ") + names[k] + " beyond point_step";
      return false;
    }
  }
  if (static_cast<bool>(cloud.is_bigendian) != kHostIsBigEndian) {
    error = "byte order other than the host's";
    return false;
  }
  if (cloud.point_step == 0 || cloud.row_step < cloud.width * cloud.point_step ||
      cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height) {
    error = "cloud data shorter than its size";
    return false;
  }
  auto coordinate = [&](const std::uint8_t* point, int k) {
    const std::uint8_t* p = point + fields[k]->offset;
    return fields[k]->datatype == sensor_msgs::PointField::FLOAT32
               ? static_cast<double>(readValue<float>(p, false))
               : readValue<double>(p, false);
  };
  // The scan's origin and axis: the cloud frame's, projected on the base frame's plane.
  const tf2::Vector3 origin = base_from_cloud.getOrigin();
  const tf2::Vector3 axis = tf2::quatRotate(base_from_cloud.getRotation(), tf2::Vector3(1, 0, 0));
  const double axis_yaw = std::atan2(axis.y(), axis.x());
  scan.angle_increment = 2.0 * slice.half_span / slice.beams;
  scan.angle_min = -slice.half_span + 0.5 * scan.angle_increment;
  scan.range_min = 0.0;
  scan.range_max = std::numeric_limits<double>::infinity();
  scan.ranges.assign(static_cast<std::size_t>(slice.beams), std::numeric_limits<float>::infinity());
  for (std::size_t row = 0; row < cloud.height; ++row) {
    for (std::size_t col = 0; col < cloud.width; ++col) {
      const std::uint8_t* point = &cloud.data[row * cloud.row_step + col * cloud.point_step];
      const tf2::Vector3 p(coordinate(point, 0), coordinate(point, 1), coordinate(point, 2));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
      const tf2::Vector3 b = base_from_cloud * p;
      if (b.z() < slice.min_height || b.z() > slice.max_height) continue;
      const double dx = b.x() - origin.x();
      const double dy = b.y() - origin.y();
      const double bearing = std::remainder(std::atan2(dy, dx) - axis_yaw, 2.0 * M_PI);
      const int beam =
          static_cast<int>(std::floor((bearing + slice.half_span) / scan.angle_increment));
      if (beam < 0 || beam >= slice.beams) continue;
      float& r = scan.ranges[static_cast<std::size_t>(beam)];
      r = std::min(r, static_cast<float>(std::hypot(dx, dy)));
    }
  }
  return true;
}

void orientScan(const tf2::Transform& map_from_sensor, PlanarScan& scan) {
  const tf2::Vector3 up = tf2::quatRotate(map_from_sensor.getRotation(), tf2::Vector3(0, 0, 1));
  if (up.z() >= 0.0) return;
  scan.angle_min = -scan.angle_min;
  scan.angle_increment = -scan.angle_increment;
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
