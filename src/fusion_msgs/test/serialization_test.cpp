// Round trips the fusion messages through ROS serialization, as a bag or a TCP link does.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <fusion_msgs/CellEvidence.h>
#include <fusion_msgs/InformationContribution.h>
#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/SensorCommand.h>
#include <fusion_msgs/SensorStatus.h>

#include <set>
#include <vector>

namespace {

template <typename M>
M roundTrip(const M& in) {
  namespace ser = ros::serialization;
  const uint32_t size = ser::serializationLength(in);
  std::vector<uint8_t> buffer(size);
  ser::OStream out(buffer.data(), size);
  ser::serialize(out, in);
  M result;
  ser::IStream stream(buffer.data(), size);
  ser::deserialize(stream, result);
  return result;
}

TEST(FusionMsgs, InformationContributionKeepsStampAndMatrices) {
  fusion_msgs::InformationContribution c;
  c.header.stamp = ros::Time(12, 500000000);
  c.sender = "compass";
  c.slot = 42;
  c.state_dim = 3;
  c.measurement_dim = 1;
  c.information_vector = {0.0, 0.0, 57.3};
  c.information_matrix = {0, 0, 0, 0, 0, 0, 0, 0, 3283.0};
  c.observation_matrix = {0.0, 0.0, 1.0};

  const auto r = roundTrip(c);
  EXPECT_EQ(r.header.stamp, c.header.stamp);
  EXPECT_EQ(r.sender, "compass");
  EXPECT_EQ(r.slot, 42u);
  EXPECT_EQ(r.state_dim, 3);
  EXPECT_EQ(r.measurement_dim, 1);
  EXPECT_EQ(r.information_vector, c.information_vector);
  EXPECT_EQ(r.information_matrix, c.information_matrix);
  EXPECT_EQ(r.observation_matrix, c.observation_matrix);
}

TEST(FusionMsgs, NodeEstimateKeepsPoseCovarianceAndStatus) {
  fusion_msgs::NodeEstimate e;
  e.node = "beacons";
  e.status = fusion_msgs::NodeEstimate::STATUS_NO_SENSOR;
  e.pose.pose.position.x = 1.5;
  e.pose.pose.orientation.w = 1.0;
  e.pose.covariance[0] = 0.01;
  e.pose.covariance[35] = 0.02;
  e.state_names = {"x", "y", "yaw"};
  e.state = {1.5, 0.0, 0.0};
  e.state_covariance.assign(9, 0.0);
  e.state_covariance[8] = 0.02;

  const auto r = roundTrip(e);
  EXPECT_EQ(r.node, "beacons");
  EXPECT_EQ(r.status, fusion_msgs::NodeEstimate::STATUS_NO_SENSOR);
  EXPECT_DOUBLE_EQ(r.pose.pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(r.pose.covariance[35], 0.02);
  EXPECT_EQ(r.state_names, e.state_names);
  EXPECT_EQ(r.state_covariance, e.state_covariance);
}

TEST(FusionMsgs, StatusConstantsAreDistinct) {
  using S = fusion_msgs::SensorStatus;
  const std::set<uint8_t> lifecycle{S::LIFECYCLE_CREATED, S::LIFECYCLE_ACTIVE,
                                    S::LIFECYCLE_ANNULLED, S::LIFECYCLE_REMOVED,
                                    S::LIFECYCLE_FAILED};
  EXPECT_EQ(lifecycle.size(), 5u);
  EXPECT_NE(S::KIND_STATE, S::KIND_ENVIRONMENT);

  using N = fusion_msgs::NodeEstimate;
  const std::set<uint8_t> node{N::STATUS_OK, N::STATUS_NO_SENSOR, N::STATUS_ISOLATED,
                               N::STATUS_PREDICTING, N::STATUS_FAILED};
  EXPECT_EQ(node.size(), 5u);

  S s;
  s.sensor = "sonar_belt";
  s.kind = S::KIND_ENVIRONMENT;
  s.lifecycle = S::LIFECYCLE_ANNULLED;
  s.last_measurement = ros::Time(3, 0);
  s.rejected = 7;
  const auto r = roundTrip(s);
  EXPECT_EQ(r.lifecycle, S::LIFECYCLE_ANNULLED);
  EXPECT_EQ(r.last_measurement, ros::Time(3, 0));
  EXPECT_EQ(r.rejected, 7u);
}

TEST(FusionMsgs, CellEvidenceKeepsCellsAndRatios) {
  fusion_msgs::CellEvidence e;
  e.header.stamp = ros::Time(30, 250000000);
  e.header.frame_id = "map";
  e.sensor = "sonar_belt";
  e.resolution = 0.1;
  e.reset = true;
  e.cell_x = {-3, 0, 120};
  e.cell_y = {7, -1, 45};
  e.log_ratio = {1.5f, -0.25f, 2.94f};

  const auto r = roundTrip(e);
  EXPECT_EQ(r.header.stamp, e.header.stamp);
  EXPECT_EQ(r.sensor, "sonar_belt");
  EXPECT_DOUBLE_EQ(r.resolution, 0.1);
  EXPECT_TRUE(r.reset);
  EXPECT_EQ(r.cell_x, e.cell_x);
  EXPECT_EQ(r.cell_y, e.cell_y);
  EXPECT_EQ(r.log_ratio, e.log_ratio);
}

TEST(FusionMsgs, SensorCommandsAreDistinct) {
  const std::set<int> commands = {
      fusion_msgs::SensorCommand::Request::ENABLE, fusion_msgs::SensorCommand::Request::ANNUL,
      fusion_msgs::SensorCommand::Request::RESET, fusion_msgs::SensorCommand::Request::REMOVE};
  EXPECT_EQ(commands.size(), 4u);
}

}  // namespace
