#pragma once
// Differential-drive odometry: the motion of base_link between two encoder samples from
// the two wheels' travelled distances, with its covariance, and its integration.
//
// Wheels follow an arc: D = (dl + dr) / 2, dtheta = (dr - dl) / track, and in base_link at
// the start of the interval dx = D sin(dtheta)/dtheta, dy = D (1 - cos(dtheta))/dtheta
// (exact for constant wheel speeds). Each wheel's distance error is independent with
// variance k |d| + q (k: slip and wheel-radius error per metre travelled; q: the two
// counter readings' quantisation), propagated through the Jacobian of (dx, dy, dtheta).

#include <array>

namespace robot_driver {
namespace encoders {

struct OdometryNoise {
  double variance_per_metre = 1e-4;    // m^2 per m travelled, per wheel (1 cm std per metre)
  double quantisation_variance = 0.0;  // m^2 per increment, per wheel
};

struct Increment {
  double dx = 0.0, dy = 0.0, dtheta = 0.0;  // m, m, rad, in base_link at the start
  double distance = 0.0;                    // D, m, signed
  std::array<double, 9> covariance{};       // row-major, (dx, dy, dtheta)
};

Increment odometryIncrement(double left_distance, double right_distance, double track,
                            const OdometryNoise& noise);

// Planar pose in the odometry frame with its covariance (x, y, yaw), row-major.
struct Pose2D {
  double x = 0.0, y = 0.0, yaw = 0.0;
  std::array<double, 9> covariance{};
};

// pose <- pose (+) increment, with first-order covariance propagation; yaw in (-pi, pi].
void integrate(Pose2D& pose, const Increment& increment);

}  // namespace encoders
}  // namespace robot_driver
