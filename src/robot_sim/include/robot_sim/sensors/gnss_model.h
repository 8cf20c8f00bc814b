#pragma once
// A GNSS receiver whose antenna sits at a lever arm in base_link. The world's map frame is a
// local ENU frame (REP-103/105: x east, y north, z up, the floor at z = 0) whose origin is a
// WGS-84 datum; the fix is the antenna's true position mapped to latitude, longitude and
// ellipsoidal altitude about that datum (GeographicLib's LocalCartesian, exact, not a flat
// earth approximation), plus white noise of the given standard deviations in east, north, up.

#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>
#include <string>

#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"

namespace robot_sim {

struct GeodeticPoint {
  double latitude = 0.0, longitude = 0.0;  // degrees
  double altitude = 0.0;                   // m above the WGS-84 ellipsoid
};

struct GnssParameters {
  bool enabled = false;
  std::string frame = "gps_link";                // the frame prefix is prepended
  double rate = 5.0;                             // Hz
  double phase = 0.1;                            // s
  Eigen::Vector3d position{0.0, 0.0, 0.6};       // m, the antenna in base_link (lever arm)
  GeodeticPoint datum{40.4509, -3.7275, 650.0};  // the map frame's origin
  double horizontal_stddev = 0.5;                // m, east and north each
  double vertical_stddev = 1.0;                  // m
};

// The antenna's position in the map frame for the robot's planar pose.
Eigen::Vector3d antennaPosition(const Pose2& pose, const Eigen::Vector3d& lever_arm);

// The map frame (ENU about a datum) and WGS-84, both ways.
class LocalTangentFrame {
 public:
  explicit LocalTangentFrame(const GeodeticPoint& datum);
  GeodeticPoint toGeodetic(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d toEnu(const GeodeticPoint& point) const;

 private:
  GeographicLib::LocalCartesian frame_;
};

struct GnssReading {
  double stamp = 0.0;
  GeodeticPoint position;
  double horizontal_stddev = 0.0, vertical_stddev = 0.0;  // m
};

class GnssModel {
 public:
  GnssModel(const GnssParameters& parameters, uint64_t seed);
  const GnssParameters& parameters() const { return parameters_; }

  // A fix at time t of a robot at the given true pose.
  GnssReading read(double t, const Pose2& pose);

 private:
  GnssParameters parameters_;
  LocalTangentFrame frame_;
  RandomStream random_;
};

}  // namespace robot_sim
