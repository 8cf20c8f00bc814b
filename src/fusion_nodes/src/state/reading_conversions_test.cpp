#include "fusion_nodes/state/reading_conversions.h"

#include "fusion_nodes/state/logical_sensor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace fusion_nodes {
namespace {

TEST(PlanarPoses, ComposeWithTheInverseIsTheIdentity) {
  const Eigen::Vector3d a(1.0, -2.0, 2.5);
  const Eigen::Vector3d b(0.5, 0.25, -3.0);
  EXPECT_TRUE(composePoses(a, invertPose(a)).isZero(1e-12));
  const Eigen::Vector3d ab = composePoses(a, b);
  EXPECT_TRUE(composePoses(invertPose(a), ab).isApprox(b, 1e-12));
  EXPECT_LE(ab.z(), M_PI);
  EXPECT_GT(ab.z(), -M_PI);
}

TEST(ImuYaw, ARotatedMountGivesTheBasesYaw) {
  // An IMU mounted upside down (roll pi) and turned a quarter (yaw pi/2) in base_link.
  tf2::Quaternion mount;
  mount.setRPY(M_PI, 0.0, M_PI / 2);
  for (double base_yaw : {0.0, 0.7, -2.0, 3.0}) {
    tf2::Quaternion base;
    base.setRPY(0.0, 0.0, base_yaw);
    const tf2::Quaternion sensor = base * mount;  // world -> sensor
    sensor_msgs::Imu imu;
    imu.orientation.x = sensor.x();
    imu.orientation.y = sensor.y();
    imu.orientation.z = sensor.z();
    imu.orientation.w = sensor.w();
    imu.orientation_covariance[8] = 0.01;
    const auto yaw = baseYawFromImu(imu, mount);
    ASSERT_TRUE(yaw.has_value());
    EXPECT_NEAR(std::remainder(*yaw - base_yaw, 2 * M_PI), 0.0, 1e-9) << base_yaw;
    // Taken as mounted straight, the same message would be wrong by the mount's yaw.
    const auto naive = baseYawFromImu(imu, tf2::Quaternion::getIdentity());
    EXPECT_GT(std::fabs(std::remainder(*naive - base_yaw, 2 * M_PI)), 0.1);
  }
}

TEST(ImuYaw, NoOrientationOrABadQuaternionIsNothing) {
  sensor_msgs::Imu imu;
  imu.orientation.w = 1.0;
  imu.orientation_covariance[0] = -1.0;  // REP-145: not given
  EXPECT_FALSE(baseYawFromImu(imu, tf2::Quaternion::getIdentity()));
  EXPECT_TRUE(std::isnan(imuYawVariance(imu)));
  imu.orientation_covariance[0] = 0.0;
  imu.orientation.w = 2.0;
  EXPECT_FALSE(baseYawFromImu(imu, tf2::Quaternion::getIdentity()));
}

TEST(ImuYawRate, ARotatedMountGivesTheBasesYawRate) {
  // Upside down (roll pi): the sensor's z points down, so it measures minus the base's turn.
  tf2::Quaternion mount;
  mount.setRPY(M_PI, 0.0, M_PI / 2);
  sensor_msgs::Imu imu;
  imu.angular_velocity.z = -0.4;
  imu.angular_velocity_covariance[8] = 1e-4;
  imu.angular_velocity_covariance[0] = 4e-4;  // x and y variances do not reach base z
  imu.angular_velocity_covariance[4] = 4e-4;
  const auto m = baseYawRateFromImu(imu, mount);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->rate, 0.4, 1e-12);
  EXPECT_NEAR(m->variance, 1e-4, 1e-12);
  EXPECT_NEAR(baseYawRateFromImu(imu, tf2::Quaternion::getIdentity())->rate, -0.4, 1e-12);
  // A pitched mount of 90 degrees: the base's yaw rate is the sensor's x rate.
  mount.setRPY(0.0, M_PI / 2, 0.0);
  imu.angular_velocity.x = -0.3;
  EXPECT_NEAR(baseYawRateFromImu(imu, mount)->rate, 0.3, 1e-9);
  EXPECT_NEAR(baseYawRateFromImu(imu, mount)->variance, 4e-4, 1e-9);
  imu.angular_velocity_covariance[0] = -1.0;  // REP-145: not given
  EXPECT_FALSE(baseYawRateFromImu(imu, mount));
  imu.angular_velocity_covariance[0] = 0.0;
  imu.angular_velocity.y = std::nan("");
  EXPECT_FALSE(baseYawRateFromImu(imu, mount));
}

TEST(OdometryTwist, SpeedYawRateAndTheirCovariance) {
  nav_msgs::Odometry odom;
  odom.twist.twist.linear.x = 0.5;
  odom.twist.twist.linear.y = 0.2;  // lateral: not a state
  odom.twist.twist.angular.z = -0.1;
  odom.twist.covariance[0] = 0.01;
  odom.twist.covariance[5] = 0.001;
  odom.twist.covariance[30] = 0.001;
  odom.twist.covariance[35] = 0.04;
  const auto m = bodyTwistFromOdometry(odom);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->twist(0), 0.5);
  EXPECT_DOUBLE_EQ(m->twist(1), -0.1);
  EXPECT_DOUBLE_EQ(m->covariance(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(m->covariance(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(m->covariance(1, 1), 0.04);
  odom.twist.twist.angular.z = std::nan("");
  EXPECT_FALSE(bodyTwistFromOdometry(odom));
}

TEST(PoseMessages, PlanarPartAndItsCovariance) {
  geometry_msgs::PoseWithCovariance p;
  p.pose.position.x = 3.0;
  p.pose.position.y = -1.0;
  p.pose.orientation.z = std::sin(0.25);
  p.pose.orientation.w = std::cos(0.25);
  p.covariance[0] = 0.04;
  p.covariance[7] = 0.09;
  p.covariance[35] = 0.01;
  p.covariance[5] = 0.002;  // (x, yaw)
  const auto m = planarFromPose(p);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->pose.z(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(m->covariance(1, 1), 0.09);
  EXPECT_DOUBLE_EQ(m->covariance(0, 2), 0.002);
  p.pose.position.x = std::nan("");
  EXPECT_FALSE(planarFromPose(p));
}

TEST(AnchoredOdometry, IntegratesIncrementsAndReanchors) {
  AnchoredOdometry odometry(Eigen::Vector3d(1.0, 1.0, M_PI / 2));
  fusion_msgs::OdometryIncrement step;
  step.dx = 1.0;  // forward, along the anchor's heading (+y in the map)
  ASSERT_TRUE(odometry.add(step));
  EXPECT_TRUE(odometry.reading().isApprox(Eigen::Vector3d(1.0, 2.0, M_PI / 2), 1e-12));
  odometry.reanchor(Eigen::Vector3d(5.0, 5.0, 0.0));
  EXPECT_TRUE(odometry.reading().isApprox(Eigen::Vector3d(5.0, 5.0, 0.0), 1e-12));
  ASSERT_TRUE(odometry.add(step));  // now forward is +x
  EXPECT_TRUE(odometry.reading().isApprox(Eigen::Vector3d(6.0, 5.0, 0.0), 1e-12));
  step.dtheta = std::nan("");
  EXPECT_FALSE(odometry.add(step));
  EXPECT_TRUE(odometry.reading().isApprox(Eigen::Vector3d(6.0, 5.0, 0.0), 1e-12));
}

fusion_msgs::BeaconRange range(int receiver, int emitter, double stamp, double r) {
  fusion_msgs::BeaconRange m;
  m.header.stamp.fromSec(stamp);
  m.receiver = static_cast<uint8_t>(receiver);
  m.emitter = static_cast<uint8_t>(emitter);
  m.range = r;
  return m;
}

TEST(BeaconRangeSet, FourRangesMakeASetAndAnIncompleteOneIsDropped) {
  using O = BeaconRangeSet::Outcome;
  BeaconRangeSet set(0.1);
  Eigen::Vector4d ranges;
  double stamp = 0.0;
  EXPECT_EQ(set.add(range(0, 0, 1.50, 7.0), &ranges, &stamp), O::kPending);
  EXPECT_EQ(set.add(range(1, 1, 1.51, 10.0), &ranges, &stamp), O::kPending);
  EXPECT_EQ(set.add(range(0, 1, 1.50, 10.5), &ranges, &stamp), O::kPending);
  EXPECT_EQ(set.add(range(1, 0, 1.52, 7.5), &ranges, &stamp), O::kComplete);
  EXPECT_TRUE(ranges.isApprox(Eigen::Vector4d(7.0, 10.5, 7.5, 10.0)));  // row 2 rx + em
  EXPECT_DOUBLE_EQ(stamp, 1.52);

  // An emitter hidden: two ranges, then the next set starts.
  EXPECT_EQ(set.add(range(0, 0, 3.0, 7.0), &ranges, &stamp), O::kPending);
  EXPECT_EQ(set.add(range(1, 0, 3.0, 7.5), &ranges, &stamp), O::kPending);
  EXPECT_EQ(set.add(range(0, 0, 4.5, 7.1), &ranges, &stamp), O::kDroppedIncomplete);
  EXPECT_EQ(set.add(range(2, 0, 4.5, 7.1), &ranges, &stamp), O::kBadIndex);
  EXPECT_EQ(set.add(range(0, 1, 4.5, -1.0), &ranges, &stamp), O::kBadRange);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/fusion_nodes_test_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(BeaconGeometry, ReadsReceiversAndEmittersAndChecksTheHeight) {
  const std::string robot = writeFile("robot.yaml", R"(
beacon_receivers:
  units:
    - {name: beacon_rx_left, x: 0.0, y: 0.30, z: 1.75}
    - {name: beacon_rx_right, x: 0.0, y: -0.30, z: 1.75}
)");
  const std::string beacons = writeFile("beacons.yaml", R"(
frame: map
emitters:
  - {name: emitter_0, x: 0.3, y: 7.7, z: 2.5}
  - {name: emitter_1, x: 11.7, y: 0.3, z: 2.5}
)");
  const auto g = loadBeaconGeometry(robot, beacons);
  EXPECT_DOUBLE_EQ(g.receivers[1].y(), -0.30);
  EXPECT_DOUBLE_EQ(g.emitters[1].x(), 11.7);
  EXPECT_NEAR(g.height, 0.75, 1e-12);

  const std::string uneven = writeFile("uneven.yaml", R"(
emitters:
  - {x: 0.3, y: 7.7, z: 2.5}
  - {x: 11.7, y: 0.3, z: 3.0}
)");
  EXPECT_THROW(loadBeaconGeometry(robot, uneven), std::runtime_error);
  EXPECT_THROW(loadBeaconGeometry(robot, "/nonexistent/beacons.yaml"), std::runtime_error);
  const std::string one = writeFile("one.yaml", "emitters:\n  - {x: 0.3, y: 7.7, z: 2.5}\n");
  EXPECT_THROW(loadBeaconGeometry(robot, one), std::runtime_error);
  for (const auto& f : {robot, beacons, uneven, one}) std::remove(f.c_str());
}

TEST(Controls, FromAnIncrementAndFromATwist) {
  fusion_msgs::OdometryIncrement inc;
  inc.start = ros::Time(10, 0);
  inc.header.stamp = ros::Time(10, 50000000);
  inc.distance = 0.02;
  inc.dtheta = -0.005;
  const auto u = controlFromIncrement(inc);
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(u->speed, 0.4, 1e-9);
  EXPECT_NEAR(u->turn_rate, -0.1, 1e-9);
  inc.header.stamp = inc.start;  // no interval
  EXPECT_FALSE(controlFromIncrement(inc));
  geometry_msgs::Twist t;
  t.linear.x = 0.3;
  t.angular.z = std::nan("");
  EXPECT_FALSE(controlFromTwist(t));
}

TEST(TimeSync, FutureDuplicateAndOutOfOrderStampsAreRejected) {
  const double now = 100.0;
  EXPECT_EQ(checkStamp(99.0, now, 98.0, 0.1), StampCheck::kOk);
  EXPECT_EQ(checkStamp(100.05, now, 98.0, 0.1), StampCheck::kOk);  // within the tolerance
  EXPECT_EQ(checkStamp(100.2, now, 98.0, 0.1), StampCheck::kFuture);
  EXPECT_EQ(checkStamp(98.0, now, 98.0, 0.1), StampCheck::kDuplicate);
  EXPECT_EQ(checkStamp(97.0, now, 98.0, 0.1), StampCheck::kOutOfOrder);
  EXPECT_EQ(checkStamp(0.0, now, -1e300, 0.1), StampCheck::kBad);
  EXPECT_EQ(checkStamp(std::nan(""), now, 98.0, 0.1), StampCheck::kBad);
  EXPECT_EQ(std::string(stampRejection(StampCheck::kFuture)), "future stamp");
}

}  // namespace
}  // namespace fusion_nodes
