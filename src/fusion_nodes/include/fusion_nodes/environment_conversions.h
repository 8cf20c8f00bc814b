#pragma once
// Conversions between the environment-fusion messages and fusion_core's maps: the sensor
// node's changed cells (MapPatch) <-> fusion_msgs/CellEvidence, the global map's rasters ->
// nav_msgs/OccupancyGrid / map_msgs/OccupancyGridUpdate, a depth image, a laser scan or a
// point cloud's horizontal slice -> a planar range scan (the range-scan evidence's input), and a
// map-frame transform -> the planar pose of a sensor's axis.

#include <fusion_core/environment/map_patch.h>
#include <fusion_core/environment/occupancy_raster.h>
#include <fusion_msgs/CellEvidence.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <octomap_msgs/Octomap.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/LinearMath/Transform.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fusion_core::environment {
struct OctomapPayload;
}

namespace fusion_nodes {

// Appends the cells of the patch that have a message (non-NaN) to `msg` (cell_x, cell_y,
// log_ratio); returns how many.
std::size_t appendPatch(const fusion_core::environment::MapPatch& patch,
                        fusion_msgs::CellEvidence& msg);

// The dense patch that covers the message's cells (NaN elsewhere). False, with `error` set,
// if the arrays differ in length or a value is not finite.
bool toPatch(const fusion_msgs::CellEvidence& msg, fusion_core::environment::MapPatch& patch,
             std::string& error);

// The raster as a whole map (header stamp and frame from the arguments).
void toOccupancyGrid(const fusion_core::environment::OccupancyRaster& raster,
                     const std::string& frame_id, const ros::Time& stamp,
                     nav_msgs::OccupancyGrid& grid);

// An update of part of the map last published as `full`: x, y are the raster's offset in it.
// False if the part does not lie inside `full` (the caller republishes the whole map).
bool toOccupancyGridUpdate(const fusion_core::environment::OccupancyRaster& part,
                           const nav_msgs::OccupancyGrid& full,
                           const fusion_core::environment::CellIndex& full_first_cell,
                           map_msgs::OccupancyGridUpdate& update);

void toOctomapMsg(const fusion_core::environment::OctomapPayload& payload,
                  const std::string& frame_id, const ros::Time& stamp, octomap_msgs::Octomap& msg);

// A planar range scan: ranges (m) at bearings angle_min + i angle_increment (rad, counter-
// clockwise from the sensor's axis); +inf where nothing is seen (no echo, REP 117).
struct PlanarScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  std::vector<float> ranges;
  double range_min = 0.0;  // m, the sensor's own limits (0 / +inf: not stated by the input)
  double range_max = std::numeric_limits<double>::infinity();
};
using DepthScan = PlanarScan;

// A planar range scan from the central rows of a depth image, 32FC1 (m along the optical axis,
// NaN where nothing is seen) or 16UC1 / mono16 (mm, 0 where nothing is seen): `beams` bearings
// evenly spaced over the camera's horizontal field of view, each the planar range
// sqrt(x^2 + z^2) of the nearest depth among the rows of the column under that bearing; +inf
// where no row sees anything. Bearings are counter-clockwise from the optical axis (a column
// right of the centre has a negative bearing).
// False, with `error` set, for another encoding, an image and camera_info of different sizes,
// a zero focal length, or rows/beams out of range.
bool depthImageToScan(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      int rows, int beams, PlanarScan& scan, std::string& error);

// A sensor_msgs/LaserScan as it is (bearings from the laser frame's x axis, its range_min /
// range_max). False, with `error` set, for a zero or non-finite angle_increment, no ranges, a
// span over 2 pi, or range limits that are not 0 <= range_min < range_max (finite).
bool laserScanToScan(const sensor_msgs::LaserScan& msg, PlanarScan& scan, std::string& error);

// A horizontal slice of a sensor_msgs/PointCloud2 (float32 or float64 fields x, y, z) as a
// planar scan from the cloud frame's origin: each point whose height in the base frame
// (base_from_cloud, z up) lies in [min_height, max_height] m, NaN points skipped, falls into the
// beam of its bearing (from the cloud frame's x axis projected on the base frame's plane) among
// `beams` over [-half_span, half_span) rad; each beam keeps its nearest point's planar distance,
// +inf where no point fell. False, with `error` set, for missing or non-float x/y/z fields, a
// byte order other than the host's, data shorter than its size, min_height > max_height,
// beams < 1 or half_span not in (0, pi].
struct CloudSlice {
  double min_height = 0.0;  // m in the base frame
  double max_height = 0.0;  // m
  int beams = 360;
  double half_span = M_PI;  // rad
};
bool pointCloudToScan(const sensor_msgs::PointCloud2& cloud, const tf2::Transform& base_from_cloud,
                      const CloudSlice& slice, PlanarScan& scan, std::string& error);

// A scan's bearings are counter-clockwise about the sensor frame's z axis: for a sensor mounted
// upside down (its z axis pointing down in map_from_sensor) they are mirrored, so that they are
// counter-clockwise about the map's z axis as the evidence expects.
void orientScan(const tf2::Transform& map_from_sensor, PlanarScan& scan);

// Planar pose (x, y, yaw of the axis) of a frame whose sensing axis is `axis` in its own
// coordinates: (1, 0, 0) for sensor_msgs/Range, (0, 0, 1) for a camera's optical frame.
struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};
PlanarPose planarPoseOf(const tf2::Transform& map_from_sensor, const tf2::Vector3& axis);

}  // namespace fusion_nodes
