#include "robot_driver/encoders/differential_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace robot_driver {
namespace encoders {
namespace {

constexpr double kTrack = 0.5;

TEST(OdometryIncrement, Straight) {
  const Increment i = odometryIncrement(0.1, 0.1, kTrack, {});
  EXPECT_DOUBLE_EQ(i.dx, 0.1);
  EXPECT_DOUBLE_EQ(i.dy, 0.0);
  EXPECT_DOUBLE_EQ(i.dtheta, 0.0);
  EXPECT_DOUBLE_EQ(i.distance, 0.1);
}

TEST(OdometryIncrement, TurnInPlace) {
  const Increment i = odometryIncrement(-0.1, 0.1, kTrack, {});
  EXPECT_DOUBLE_EQ(i.dx, 0.0);
  EXPECT_DOUBLE_EQ(i.dy, 0.0);
  EXPECT_DOUBLE_EQ(i.dtheta, 0.4);
}

TEST(OdometryIncrement, ArcEndsOnTheCircle) {
  // Left wheel on a circle of radius 1 m, right on 1.5 m, a quarter turn to the left.
  const double dl = 1.0 * M_PI / 2, dr = 1.5 * M_PI / 2;
  const Increment i = odometryIncrement(dl, dr, kTrack, {});
  EXPECT_NEAR(i.dtheta, M_PI / 2, 1e-12);
  // Centre at (0, 1.25): a quarter turn ends at (1.25, 1.25).
  EXPECT_NEAR(i.dx, 1.25, 1e-12);
  EXPECT_NEAR(i.dy, 1.25, 1e-12);
}

TEST(OdometryIncrement, SmallAngleSeriesMatchesTheClosedForm) {
  const double d0 = 0.2;
  for (double skew : {1e-7, 5e-5, 2e-4, 2.4e-3, 2.6e-3, 0.01}) {  // both sides of the switch
    const double dl = d0 - skew, dr = d0 + skew, d = 0.5 * (dl + dr);
    const Increment i = odometryIncrement(dl, dr, kTrack, {});
    const double th = (dr - dl) / kTrack;  // the rounded inputs the function sees
    const double dx = d * std::sin(th) / th, dy = d * 2 * std::pow(std::sin(th / 2), 2) / th;
    EXPECT_NEAR(i.dx, dx, 1e-14 * dx);
    EXPECT_NEAR(i.dy, dy, 1e-12 * dy);
  }
}

// Central differences of (dx, dy, dtheta) in (dl, dr).
void numericJacobian(double dl, double dr, double J[3][2]) {
  const double h = 1e-6;
  for (int w = 0; w < 2; ++w) {
    const Increment p = odometryIncrement(dl + (w == 0 ? h : 0), dr + (w == 1 ? h : 0), kTrack, {});
    const Increment m = odometryIncrement(dl - (w == 0 ? h : 0), dr - (w == 1 ? h : 0), kTrack, {});
    J[0][w] = (p.dx - m.dx) / (2 * h);
    J[1][w] = (p.dy - m.dy) / (2 * h);
    J[2][w] = (p.dtheta - m.dtheta) / (2 * h);
  }
}

TEST(OdometryIncrement, CovarianceIsTheJacobianPropagationOfTheWheelNoise) {
  OdometryNoise noise;
  noise.variance_per_metre = 1e-4;
  noise.quantisation_variance = 1e-8;
  for (auto [dl, dr] : {std::pair{0.05, 0.05}, {0.03, 0.06}, {-0.04, 0.04}, {0.2, -0.1}}) {
    const Increment i = odometryIncrement(dl, dr, kTrack, noise);
    double J[3][2];
    numericJacobian(dl, dr, J);
    const double var[2] = {1e-4 * std::fabs(dl) + 1e-8, 1e-4 * std::fabs(dr) + 1e-8};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        const double expected = J[r][0] * var[0] * J[c][0] + J[r][1] * var[1] * J[c][1];
        EXPECT_NEAR(i.covariance[3 * r + c], expected, 1e-12) << dl << " " << dr;
        EXPECT_DOUBLE_EQ(i.covariance[3 * r + c], i.covariance[3 * c + r]);
      }
    }
    EXPECT_GT(i.covariance[8], 0.0);
  }
}

TEST(Integrate, SquareReturnsToTheStartWithGrowingCovariance) {
  Pose2D pose;
  OdometryNoise noise;
  double previous_trace = 0.0;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      integrate(pose, odometryIncrement(0.1, 0.1, kTrack, noise));
    }
    const double turn = M_PI / 2 * kTrack / 2;  // quarter turn in place
    integrate(pose, odometryIncrement(-turn, turn, kTrack, noise));
    const double trace = pose.covariance[0] + pose.covariance[4] + pose.covariance[8];
    EXPECT_GT(trace, previous_trace);
    previous_trace = trace;
  }
  EXPECT_NEAR(pose.x, 0.0, 1e-12);
  EXPECT_NEAR(pose.y, 0.0, 1e-12);
  EXPECT_NEAR(pose.yaw, 0.0, 1e-12);
}

TEST(Integrate, YawStaysInRepRange) {
  Pose2D pose;
  for (int k = 0; k < 100; ++k) {
    integrate(pose, odometryIncrement(-0.05, 0.05, kTrack, {}));
    EXPECT_GT(pose.yaw, -M_PI);
    EXPECT_LE(pose.yaw, M_PI);
  }
  EXPECT_NEAR(pose.yaw, std::remainder(100 * 0.2, 2 * M_PI), 1e-9);
}

}  // namespace
}  // namespace encoders
}  // namespace robot_driver
