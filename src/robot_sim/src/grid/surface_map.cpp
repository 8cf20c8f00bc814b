#include "robot_sim/grid/surface_map.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace robot_sim {

SurfaceMap::SurfaceMap(const OccupancyGrid& grid, const SurfaceParameters& parameters)
    : geometry_(grid.geometry()),
      normal_(grid.geometry().size(), std::numeric_limits<float>::quiet_NaN()) {
  const int k = std::max(1, parameters.window_cells);
  const int w = geometry_.width(), h = geometry_.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!grid.occupied({x, y})) continue;
      // Only cells that border free space can reflect.
      const bool boundary = !grid.occupied({x + 1, y}) || !grid.occupied({x - 1, y}) ||
                            !grid.occupied({x, y + 1}) || !grid.occupied({x, y - 1});
      if (!boundary) continue;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      int n = 0;
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx)
          if (grid.occupied({x + dx, y + dy})) {
            mean += Eigen::Vector2d(dx, dy);
            ++n;
          }
      mean /= n;
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx)
          if (grid.occupied({x + dx, y + dy})) {
            const Eigen::Vector2d v = Eigen::Vector2d(dx, dy) - mean;
            cov += v * v.transpose();
          }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      const double major = eig.eigenvalues()(1), minor = eig.eigenvalues()(0);
      if (major <= 0.0 || minor > parameters.corner_eigen_ratio * major) continue;  // diffuse
      // The normal is the direction of least spread.
      const Eigen::Vector2d normal = eig.eigenvectors().col(0);
      normal_[geometry_.linear({x, y})] = static_cast<float>(std::atan2(normal.y(), normal.x()));
    }
  }
}

double SurfaceMap::incidence(const CellIndex& c, const Eigen::Vector2d& from) const {
  const float n = normal_[index(c)];
  if (n != n) return 0.0;
  const Eigen::Vector2d v = from - geometry_.centre(c);
  const double cos_angle = std::abs(std::cos(n) * v.x() + std::sin(n) * v.y()) / v.norm();
  return std::acos(std::min(1.0, cos_angle));
}

}  // namespace robot_sim
