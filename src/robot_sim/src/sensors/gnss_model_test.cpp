#include "robot_sim/sensors/gnss_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot_sim/common/angles.h"

namespace robot_sim {
namespace {

TEST(GnssModel, TheAntennaFollowsThePose) {
  const Eigen::Vector3d a = antennaPosition({1.0, 2.0, kPi / 2}, {0.3, -0.1, 0.6});
  EXPECT_NEAR(a.x(), 1.1, 1e-12);
  EXPECT_NEAR(a.y(), 2.3, 1e-12);
  EXPECT_NEAR(a.z(), 0.6, 1e-12);
}

TEST(GnssModel, TheMapFrameMapsToWgs84AndBack) {
  const GeodeticPoint datum{40.4509, -3.7275, 650.0};
  const LocalTangentFrame frame(datum);
  const GeodeticPoint origin = frame.toGeodetic(Eigen::Vector3d::Zero());
  EXPECT_NEAR(origin.latitude, datum.latitude, 1e-12);
  EXPECT_NEAR(origin.longitude, datum.longitude, 1e-12);
  EXPECT_NEAR(origin.altitude, datum.altitude, 1e-6);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(100.0, -50.0, 3.0), Eigen::Vector3d(-2000.0, 1500.0, -20.0)}) {
    const Eigen::Vector3d back = frame.toEnu(frame.toGeodetic(p));
    EXPECT_LT((back - p).norm(), 1e-6) << p.transpose();
  }
  // Against the WGS-84 radii of curvature at the datum, for 100 m north and 100 m east.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double s = std::sin(degToRad(datum.latitude));
  const double w = std::sqrt(1 - e2 * s * s);
  const double meridian = a * (1 - e2) / (w * w * w), normal = a / w;
  const GeodeticPoint north = frame.toGeodetic({0.0, 100.0, 0.0});
  EXPECT_NEAR(north.latitude - datum.latitude, radToDeg(100.0 / (meridian + datum.altitude)), 1e-8);
  EXPECT_NEAR(north.longitude, datum.longitude, 1e-12);
  const GeodeticPoint east = frame.toGeodetic({100.0, 0.0, 0.0});
  const double parallel = (normal + datum.altitude) * std::cos(degToRad(datum.latitude));
  EXPECT_NEAR(east.longitude - datum.longitude, radToDeg(100.0 / parallel), 1e-8);
  // The earth curves away from the tangent plane: r^2 / 2R below it, about 0.8 mm at 100 m.
  EXPECT_NEAR(east.altitude - datum.altitude, 100.0 * 100.0 / (2 * normal), 1e-4);
}

TEST(GnssModel, FixesScatterWithTheirStandardDeviation) {
  GnssParameters p;
  p.horizontal_stddev = 0.4;
  p.vertical_stddev = 0.9;
  GnssModel gnss(p, 3), same(p, 3);
  const LocalTangentFrame frame(p.datum);
  const Pose2 pose{20.0, -10.0, 1.0};
  const Eigen::Vector3d truth = antennaPosition(pose, p.position);
  const int n = 10000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), squares = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const GnssReading r = gnss.read(i * 0.2, pose);
    EXPECT_EQ(r.position.latitude, same.read(i * 0.2, pose).position.latitude);
    EXPECT_DOUBLE_EQ(r.horizontal_stddev, 0.4);
    const Eigen::Vector3d e = frame.toEnu(r.position) - truth;
    sum += e;
    squares += e.cwiseProduct(e);
  }
  const Eigen::Vector3d sigma(0.4, 0.4, 0.9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k] / n, 0.0, 4 * sigma[k] / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(squares[k] / n), sigma[k], 0.04 * sigma[k]);
  }
}

}  // namespace
}  // namespace robot_sim
