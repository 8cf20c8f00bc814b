#include "fusion_nodes/planar_pose_conversions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fusion_nodes {
namespace {

TEST(PlanarPoseConversions, RoundTripKeepsMeanAndCovariance) {
  Eigen::Matrix3d p;
  p << 0.04, 0.01, 0.002, 0.01, 0.09, 0.003, 0.002, 0.003, 0.0009;
  for (double yaw : {0.0, 1.0, -2.5, M_PI - 1e-9, -M_PI + 1e-9}) {
    const Eigen::Vector3d mean(1.25, -3.5, yaw);
    fusion_msgs::NodeEstimate msg;
    msg.node = "odometry";
    msg.header.stamp = ros::Time(7, 0);
    msg.pose = toPoseWithCovariance(mean, p);

    const auto e = toPlanarEstimate(msg);
    EXPECT_EQ(e.node, "odometry");
    EXPECT_DOUBLE_EQ(e.stamp, 7.0);
    EXPECT_NEAR(e.mean.x(), 1.25, 1e-12);
    EXPECT_NEAR(e.mean.y(), -3.5, 1e-12);
    EXPECT_NEAR(std::remainder(e.mean.z() - yaw, 2 * M_PI), 0.0, 1e-9) << "yaw " << yaw;
    EXPECT_TRUE(e.covariance.isApprox(p, 1e-15));
  }
}

TEST(PlanarPoseConversions, YawGoesToTheStandardCovarianceSlot) {
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
  p(2, 2) = 0.25;
  const auto msg = toPoseWithCovariance(Eigen::Vector3d::Zero(), p);
  EXPECT_DOUBLE_EQ(msg.covariance[35], 0.25);  // (yaw, yaw)
  EXPECT_DOUBLE_EQ(msg.covariance[0], 1.0);    // (x, x)
  EXPECT_GT(msg.covariance[14], 1e3);          // z is not estimated
  EXPECT_DOUBLE_EQ(msg.pose.position.z, 0.0);
}

TEST(PlanarPoseConversions, YawOfAQuarterTurn) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(M_PI / 4);
  q.w = std::cos(M_PI / 4);
  EXPECT_NEAR(yawOf(q), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace fusion_nodes
