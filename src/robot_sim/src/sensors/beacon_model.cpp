#include "robot_sim/sensors/beacon_model.h"

#include "robot_sim/grid/grid_line_iterator.h"

namespace robot_sim {

bool lineOfSight(const World& world, const Eigen::Vector2d& receiver,
                 const Eigen::Vector2d& emitter, double emitter_clearance) {
  const GridGeometry& g = world.geometry();
  const double reach = (emitter - receiver).norm() - emitter_clearance;
  for (GridLineIterator it(g, receiver, emitter); !it.isPastEnd(); ++it) {
    if (it.distance() > reach) break;
    if (world.occupied(*it)) return false;
  }
  return true;
}

BeaconMeasurement measureBeacon(const World& world, const Eigen::Vector3d& receiver,
                                const Eigen::Vector3d& emitter, const BeaconParameters& p,
                                RandomStream& random) {
  BeaconMeasurement m;
  const double noise = random.gaussian(p.range_stddev);  // drawn always: fixed stream order
  m.true_range = (emitter - receiver).norm();
  m.occluded = !lineOfSight(world, receiver.head<2>(), emitter.head<2>(), p.emitter_clearance);
  m.valid = !m.occluded && m.true_range <= p.max_range;
  if (m.valid) m.range = std::max(0.0, m.true_range + noise);
  return m;
}

}  // namespace robot_sim
