#include "robot_sim/sensors/sonar_model.h"

#include <algorithm>
#include <cmath>

#include "robot_sim/grid/angular_shadow.h"
#include "robot_sim/grid/cone_iterator.h"

namespace robot_sim {
namespace {

// Angular extent of a cell seen from `apex`, relative to `axis`.
void angularExtent(const GridGeometry& g, const CellIndex& c, const Eigen::Vector2d& apex,
                   double axis, double& low, double& high) {
  const Eigen::Vector2d centre = g.centre(c);
  const double h = g.resolution() / 2;
  const double mid = wrapAngle(std::atan2(centre.y() - apex.y(), centre.x() - apex.x()) - axis);
  low = high = mid;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d corner = centre + Eigen::Vector2d((k & 1) ? h : -h, (k & 2) ? h : -h);
    // Relative to the centre's direction, so that the extent never wraps around +-pi.
    const double a =
        mid + wrapAngle(std::atan2(corner.y() - apex.y(), corner.x() - apex.x()) - axis - mid);
    low = std::min(low, a);
    high = std::max(high, a);
  }
}

}  // namespace

Echo traceEcho(const World& world, const Pose2& pose, const SonarParameters& p) {
  Echo echo;
  const GridGeometry& g = world.geometry();
  const Eigen::Vector2d apex = pose.position();
  AngularShadow shadow(-p.half_angle, p.half_angle);
  for (ConeIterator it(g, apex, pose.yaw, p.half_angle, p.max_range + g.resolution());
       !it.isPastEnd(); ++it) {
    if (!world.occupied(*it)) continue;
    double low, high;
    angularExtent(g, *it, apex, pose.yaw, low, high);
    if (shadow.covers(low, high)) continue;  // hidden behind nearer cells
    shadow.add(low, high);
    bool diffuse = false;
    const double incidence = world.incidence(*it, apex, diffuse);
    const bool returns = diffuse || incidence <= p.critical_angle;
    if (returns) {
      const double range = std::max(0.0, it.distance() - g.resolution() / 2);
      if (range > p.max_range) break;
      if (range < p.min_range) {
        echo.masked_by_dead_zone = true;
      } else {
        echo.found = true;
        echo.range = range;
        echo.point = g.centre(*it);
        echo.incidence = incidence;
        return echo;
      }
    }
    if (shadow.full()) break;
  }
  return echo;
}

SonarMeasurement measureSonar(const Echo& echo, double path_range, const SonarParameters& p,
                              RandomStream& random) {
  SonarMeasurement m;
  // Draw every random number in a fixed order, so that one reading's outcome never shifts
  // the noise of the next.
  const bool spurious = random.bernoulli(p.spurious_probability);
  const double spurious_range = random.uniform(p.min_range, p.max_range);
  const bool missed = random.bernoulli(p.miss_probability);
  const double noise = random.gaussian();
  double range = path_range + noise * (p.range_stddev + p.range_stddev_per_metre * path_range);
  const bool real = echo.found && !missed && range >= p.min_range && range <= p.max_range;
  // The receiver reports the first echo above its threshold: a false one may come first.
  if (spurious && (!real || spurious_range < range)) {
    range = spurious_range;
  } else if (!real) {
    return m;
  }
  m.echo = true;
  m.range = range;
  return m;
}

}  // namespace robot_sim
