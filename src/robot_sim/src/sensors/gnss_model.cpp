#include "robot_sim/sensors/gnss_model.h"

#include <GeographicLib/Geocentric.hpp>

namespace robot_sim {

Eigen::Vector3d antennaPosition(const Pose2& pose, const Eigen::Vector3d& lever_arm) {
  const Eigen::Vector2d xy = pose.transform(lever_arm.head<2>());
  return {xy.x(), xy.y(), lever_arm.z()};
}

LocalTangentFrame::LocalTangentFrame(const GeodeticPoint& datum)
    : frame_(datum.latitude, datum.longitude, datum.altitude, GeographicLib::Geocentric::WGS84()) {}

GeodeticPoint LocalTangentFrame::toGeodetic(const Eigen::Vector3d& enu) const {
  GeodeticPoint g;
  frame_.Reverse(enu.x(), enu.y(), enu.z(), g.latitude, g.longitude, g.altitude);
  return g;
}

Eigen::Vector3d LocalTangentFrame::toEnu(const GeodeticPoint& point) const {
  Eigen::Vector3d enu;
  frame_.Forward(point.latitude, point.longitude, point.altitude, enu.x(), enu.y(), enu.z());
  return enu;
}

GnssModel::GnssModel(const GnssParameters& parameters, uint64_t seed)
    : parameters_(parameters), frame_(parameters.datum), random_(seed, "gnss") {}

GnssReading GnssModel::read(double t, const Pose2& pose) {
  Eigen::Vector3d enu = antennaPosition(pose, parameters_.position);
  enu.x() += random_.gaussian(parameters_.horizontal_stddev);
  enu.y() += random_.gaussian(parameters_.horizontal_stddev);
  enu.z() += random_.gaussian(parameters_.vertical_stddev);
  GnssReading r;
  r.stamp = t;
  r.position = frame_.toGeodetic(enu);
  r.horizontal_stddev = parameters_.horizontal_stddev;
  r.vertical_stddev = parameters_.vertical_stddev;
  return r;
}

}  // namespace robot_sim
