#include "fusion_core/state/local_enu_frame.h"

#include <cmath>

namespace fusion_core {
namespace state {

bool isValidGeodetic(const GeodeticPoint& p) {
  return std::isfinite(p.latitude) && std::isfinite(p.longitude) && std::isfinite(p.altitude) &&
         std::fabs(p.latitude) <= 90.0 && std::fabs(p.longitude) <= 180.0;
}

LocalEnuFrame::LocalEnuFrame(const GeodeticPoint& datum) { setDatum(datum); }

bool LocalEnuFrame::setDatum(const GeodeticPoint& datum) {
  if (!isValidGeodetic(datum)) return false;
  projection_.Reset(datum.latitude, datum.longitude, datum.altitude);
  datum_ = datum;
  has_datum_ = true;
  return true;
}

bool LocalEnuFrame::toEnu(const GeodeticPoint& p, Eigen::Vector3d& enu) {
  if (!isValidGeodetic(p)) return false;
  if (!has_datum_) setDatum(p);
  double e, n, u;
  projection_.Forward(p.latitude, p.longitude, p.altitude, e, n, u);
  enu = Eigen::Vector3d(e, n, u);
  return true;
}

bool LocalEnuFrame::toGeodetic(const Eigen::Vector3d& enu, GeodeticPoint& p) const {
  if (!has_datum_ || !enu.allFinite()) return false;
  projection_.Reverse(enu.x(), enu.y(), enu.z(), p.latitude, p.longitude, p.altitude);
  return true;
}

}  // namespace state
}  // namespace fusion_core
