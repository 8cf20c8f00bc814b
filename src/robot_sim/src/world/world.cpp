#include "robot_sim/world/world.h"

#include <cmath>
#include <stdexcept>

#include "robot_sim/grid/polygon_iterator.h"

namespace robot_sim {

World::World(OccupancyGrid truth, const SurfaceParameters& surfaces,
             std::vector<MovingObstacle> obstacles, MagneticField magnetic)
    : truth_(std::move(truth)),
      surfaces_(truth_, surfaces),
      obstacles_(std::move(obstacles)),
      magnetic_(std::move(magnetic)),
      poses_(obstacles_.size()),
      owner_(truth_.geometry().size(), kFree) {
  if (obstacles_.size() > 30000) throw std::invalid_argument("too many moving obstacles");
  for (std::size_t i = 0; i < owner_.size(); ++i)
    if (truth_.cells()[i] == CellState::kOccupied) owner_[i] = kStatic;
  update(0.0);
}

void World::update(double t) {
  if (t == time_) return;
  time_ = t;
  for (std::size_t i : stamped_) owner_[i] = kFree;
  stamped_.clear();
  const GridGeometry& g = geometry();
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const MovingObstacle& o = obstacles_[k];
    poses_[k] = o.poseAt(t);
    auto stamp = [&](const CellIndex& c) {
      const std::size_t i = g.linear(c);
      if (owner_[i] != kFree) return;  // walls stay walls; the first obstacle wins an overlap
      owner_[i] = static_cast<int16_t>(k);
      stamped_.push_back(i);
    };
    if (o.spec().shape == MovingObstacleSpec::Shape::kCircle) {
      for (CircleIterator it(g, poses_[k].position(), o.spec().radius); !it.isPastEnd(); ++it)
        stamp(*it);
    } else {
      for (PolygonIterator it(g, o.outline(poses_[k])); !it.isPastEnd(); ++it) stamp(*it);
    }
  }
}

double World::incidence(const CellIndex& c, const Eigen::Vector2d& from, bool& diffuse) const {
  const int k = movingObstacleAt(c);
  if (k < 0) {
    diffuse = surfaces_.diffuse(c);
    return surfaces_.incidence(c, from);
  }
  // A cylinder faces every direction: its nearest point always returns the echo.
  diffuse = false;
  if (obstacles_[k].spec().shape == MovingObstacleSpec::Shape::kCircle) return 0.0;
  const Eigen::Vector2d centre = geometry().centre(c);
  const Eigen::Vector2d normal = obstacles_[k].surfaceNormal(poses_[k], centre);
  diffuse = normal.isZero();
  if (diffuse) return 0.0;
  const Eigen::Vector2d v = (from - centre).normalized();
  return std::acos(std::min(1.0, std::abs(normal.dot(v))));
}

double World::heightAt(const CellIndex& c) const {
  const int k = movingObstacleAt(c);
  return k >= 0 ? obstacles_[k].spec().height : wall_height_;
}

bool World::collides(const std::vector<Eigen::Vector2d>& footprint) const {
  const GridGeometry& g = geometry();
  const Eigen::Vector2d lo = g.origin(), hi = g.extentMax();
  for (const auto& p : footprint)
    if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y()) return true;
  for (PolygonIterator it(g, footprint); !it.isPastEnd(); ++it)
    if (occupied(*it)) return true;
  return false;
}

}  // namespace robot_sim
