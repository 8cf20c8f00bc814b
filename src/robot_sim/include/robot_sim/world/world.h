#pragma once
// The simulated world at one instant: the static true map, its surface orientations, and the
// moving obstacles stamped into a composite grid that every sensor model reads.

#include <cstdint>
#include <vector>

#include "robot_sim/grid/occupancy_grid.h"
#include "robot_sim/grid/surface_map.h"
#include "robot_sim/world/magnetic_field.h"
#include "robot_sim/world/moving_obstacle.h"

namespace robot_sim {

class World {
 public:
  World(OccupancyGrid truth, const SurfaceParameters& surfaces,
        std::vector<MovingObstacle> obstacles, MagneticField magnetic = {});

  // Moves the obstacles to their poses at time t.
  void update(double t);
  double time() const { return time_; }

  const GridGeometry& geometry() const { return truth_.geometry(); }
  const OccupancyGrid& truth() const { return truth_; }
  const MagneticField& magnetic() const { return magnetic_; }
  const std::vector<MovingObstacle>& obstacles() const { return obstacles_; }
  const std::vector<Pose2>& obstaclePoses() const { return poses_; }

  // Occupied by a wall, a static obstacle or a moving obstacle now. Outside the grid: free.
  bool occupied(const CellIndex& c) const {
    return geometry().contains(c) && owner_[geometry().linear(c)] != kFree;
  }
  // Index of the moving obstacle in the cell, or -1.
  int movingObstacleAt(const CellIndex& c) const {
    if (!geometry().contains(c)) return -1;
    const int16_t o = owner_[geometry().linear(c)];
    return o >= 0 ? o : -1;
  }
  // Incidence angle (0 .. pi/2) of a ray from `from` on the surface in cell c, and whether
  // the cell reflects diffusely (corners, edges, posts).
  double incidence(const CellIndex& c, const Eigen::Vector2d& from, bool& diffuse) const;
  // Height of what occupies the cell (walls: wall_height), for the camera.
  double heightAt(const CellIndex& c) const;
  void setWallHeight(double h) { wall_height_ = h; }
  // True when the robot's footprint polygon overlaps an occupied cell or leaves the grid.
  bool collides(const std::vector<Eigen::Vector2d>& footprint) const;

 private:
  static constexpr int16_t kFree = -2;
  static constexpr int16_t kStatic = -1;

  OccupancyGrid truth_;
  SurfaceMap surfaces_;
  std::vector<MovingObstacle> obstacles_;
  MagneticField magnetic_;
  std::vector<Pose2> poses_;
  std::vector<int16_t> owner_;        // kFree, kStatic or the moving obstacle's index
  std::vector<std::size_t> stamped_;  // cells the moving obstacles cover now
  double time_ = -1.0;
  double wall_height_ = 2.5;
};

}  // namespace robot_sim
