#pragma once
// A local East-North-Up frame for GNSS fixes (sensor_msgs/NavSatFix): WGS-84 geodetic
// coordinates to metres about a datum, with GeographicLib. The datum is given (configuration)
// or taken from the first valid fix. The map frame of the filter is this ENU frame (REP-103:
// x east, y north).

#include <GeographicLib/LocalCartesian.hpp>

#include <Eigen/Core>

namespace fusion_core {
namespace state {

struct GeodeticPoint {
  double latitude = 0.0;   // degrees, WGS-84, [-90, 90]
  double longitude = 0.0;  // degrees, [-180, 180]
  double altitude = 0.0;   // m above the ellipsoid
};

// True for finite coordinates within their ranges.
bool isValidGeodetic(const GeodeticPoint& p);

class LocalEnuFrame {
 public:
  LocalEnuFrame() = default;  // datum from the first valid fix
  explicit LocalEnuFrame(const GeodeticPoint& datum);

  bool hasDatum() const { return has_datum_; }
  const GeodeticPoint& datum() const { return datum_; }
  // Sets (or moves) the datum; false for an invalid point.
  bool setDatum(const GeodeticPoint& datum);

  // East, north, up (m) of p. Takes p as the datum if there is none yet. False (enu
  // unchanged) for an invalid point.
  bool toEnu(const GeodeticPoint& p, Eigen::Vector3d& enu);
  // The inverse, for output (a fused position as a NavSatFix). False without a datum.
  bool toGeodetic(const Eigen::Vector3d& enu, GeodeticPoint& p) const;

 private:
  GeographicLib::LocalCartesian projection_;
  GeodeticPoint datum_;
  bool has_datum_ = false;
};

}  // namespace state
}  // namespace fusion_core
