#pragma once
// Conversions between the environment-fusion messages and fusion_core's maps: the sensor
// node's changed cells (MapPatch) <-> fusion_msgs/CellEvidence, the global map's rasters ->
// nav_msgs/OccupancyGrid / map_msgs/OccupancyGridUpdate, a depth image -> the vision range
// scan, and a map-frame transform -> the planar pose of a sensor's axis.

#include <fusion_core/environment/map_patch.h>
#include <fusion_core/environment/occupancy_raster.h>
#include <fusion_msgs/CellEvidence.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <octomap_msgs/Octomap.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/LinearMath/Transform.h>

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

// A planar range scan from the central rows of a 32FC1 depth image (m along the optical axis,
// NaN where nothing is seen): `beams` bearings evenly spaced over the camera's horizontal field
// of view, each the planar range sqrt(x^2 + z^2) of the nearest finite depth among the rows of
// the column under that bearing; +inf where no row sees anything. Bearings are counter-
// clockwise from the optical axis (a column right of the centre has a negative bearing).
struct DepthScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  std::vector<float> ranges;
};
// False, with `error` set, for a wrong encoding, an image and camera_info of different sizes,
// a zero focal length, or rows/beams out of range.
bool depthImageToScan(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                      int rows, int beams, DepthScan& scan, std::string& error);

// Planar pose (x, y, yaw of the axis) of a frame whose sensing axis is `axis` in its own
// coordinates: (1, 0, 0) for sensor_msgs/Range, (0, 0, 1) for a camera's optical frame.
struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};
PlanarPose planarPoseOf(const tf2::Transform& map_from_sensor, const tf2::Vector3& axis);

}  // namespace fusion_nodes
