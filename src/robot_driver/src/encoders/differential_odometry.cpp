#include "robot_driver/encoders/differential_odometry.h"

#include <cmath>

namespace robot_driver {
namespace encoders {
namespace {

using Mat3 = std::array<double, 9>;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return c;
}

Mat3 transpose(const Mat3& a) {
  Mat3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[3 * i + j] = a[3 * j + i];
  return t;
}

// sin(x)/x, (1 - cos x)/x and their derivatives, with series near 0.
struct ArcTerms {
  double s, c, ds, dc;
};
ArcTerms arcTerms(double x) {
  if (std::fabs(x) < 1e-2) {  // Taylor series: the closed forms cancel catastrophically
    const double x2 = x * x;
    return {1.0 - x2 / 6.0 + x2 * x2 / 120.0, x / 2.0 - x * x2 / 24.0 + x * x2 * x2 / 720.0,
            -x / 3.0 + x * x2 / 30.0, 0.5 - x2 / 8.0 + x2 * x2 / 144.0};
  }
  const double sn = std::sin(x), cs = std::cos(x);
  const double one_minus_cos = 2.0 * std::sin(0.5 * x) * std::sin(0.5 * x);
  return {sn / x, one_minus_cos / x, (x * cs - sn) / (x * x), (x * sn - one_minus_cos) / (x * x)};
}

}  // namespace

Increment odometryIncrement(double left_distance, double right_distance, double track,
                            const OdometryNoise& noise) {
  Increment inc;
  inc.distance = 0.5 * (left_distance + right_distance);
  inc.dtheta = (right_distance - left_distance) / track;
  const ArcTerms t = arcTerms(inc.dtheta);
  inc.dx = inc.distance * t.s;
  inc.dy = inc.distance * t.c;

  // J = d(dx, dy, dtheta) / d(dl, dr) via (D, dtheta).
  const double dD = 0.5, dth_l = -1.0 / track, dth_r = 1.0 / track;
  const double jx_D = t.s, jx_th = inc.distance * t.ds;
  const double jy_D = t.c, jy_th = inc.distance * t.dc;
  const double J[3][2] = {{jx_D * dD + jx_th * dth_l, jx_D * dD + jx_th * dth_r},
                          {jy_D * dD + jy_th * dth_l, jy_D * dD + jy_th * dth_r},
                          {dth_l, dth_r}};
  const double var[2] = {
      noise.variance_per_metre * std::fabs(left_distance) + noise.quantisation_variance,
      noise.variance_per_metre * std::fabs(right_distance) + noise.quantisation_variance};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      inc.covariance[3 * i + j] = J[i][0] * var[0] * J[j][0] + J[i][1] * var[1] * J[j][1];
  return inc;
}

void integrate(Pose2D& pose, const Increment& inc) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  // F = d(pose') / d(pose), G = d(pose') / d(increment).
  const Mat3 F = {1, 0, -s * inc.dx - c * inc.dy, 0, 1, c * inc.dx - s * inc.dy, 0, 0, 1};
  const Mat3 G = {c, -s, 0, s, c, 0, 0, 0, 1};
  const Mat3 a = multiply(multiply(F, pose.covariance), transpose(F));
  const Mat3 b = multiply(multiply(G, inc.covariance), transpose(G));
  for (int i = 0; i < 9; ++i) pose.covariance[i] = a[i] + b[i];
  pose.x += c * inc.dx - s * inc.dy;
  pose.y += s * inc.dx + c * inc.dy;
  pose.yaw = std::remainder(pose.yaw + inc.dtheta, 2.0 * M_PI);
  if (pose.yaw <= -M_PI) pose.yaw += 2.0 * M_PI;
}

}  // namespace encoders
}  // namespace robot_driver
