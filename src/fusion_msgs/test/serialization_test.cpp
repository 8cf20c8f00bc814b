// Round trips the fusion messages through ROS serialization, as a bag or a TCP link does.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <fusion_msgs/CellEvidence.h>
#include <fusion_msgs/GetAccounting.h>
#include <fusion_msgs/InformationContribution.h>
#include <fusion_msgs/NodeAccounting.h>
#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/SensorCommand.h>
#include <fusion_msgs/SensorStatus.h>
#include <fusion_msgs/SetPose.h>
#include <ros/message_traits.h>

#include <cmath>
#include <limits>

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
  c.layout = "common";
  c.reference = {1.0, 2.0, std::numeric_limits<double>::quiet_NaN()};

  const auto r = roundTrip(c);
  EXPECT_EQ(r.layout, "common");
  ASSERT_EQ(r.reference.size(), 3u);
  EXPECT_DOUBLE_EQ(r.reference[1], 2.0);
  EXPECT_TRUE(std::isnan(r.reference[2]));  // unknown entries travel as NaN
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
  using R = fusion_msgs::SensorCommand::Request;
  const std::set<int> commands = {R::ENABLE,     R::ANNUL,    R::RESET, R::REMOVE,
                                  R::SET_PERIOD, R::SET_MODE, R::FOCUS};
  EXPECT_EQ(commands.size(), 7u);
}

TEST(FusionMsgs, NodeAccountingKeepsEveryPair) {
  fusion_msgs::NodeAccounting a;
  a.node = "beacons";
  a.readings = 40;
  a.internal_rejected = 2;
  a.future = 1;
  fusion_msgs::PeerCounters p;
  p.sender = "compass";
  p.sender_slots = 60;
  p.received = 58;
  p.not_received = 2;
  p.validated = 55;
  p.obsolete = 3;
  p.wrong_layout = 0;
  a.peers = {p, p};
  a.peers[1].sender = "odometry";
  fusion_msgs::GetAccounting::Response response;
  response.accounting = a;

  const auto r = roundTrip(response).accounting;
  EXPECT_EQ(r.node, "beacons");
  EXPECT_EQ(r.internal_rejected, 2u);
  EXPECT_EQ(r.future, 1u);
  ASSERT_EQ(r.peers.size(), 2u);
  EXPECT_EQ(r.peers[0].sender, "compass");
  EXPECT_EQ(r.peers[1].sender, "odometry");
  EXPECT_EQ(r.peers[1].not_received, 2u);
  EXPECT_EQ(r.peers[1].validated, 55u);
}

// The wire contract between state-fusion nodes, possibly on other hosts or in bags: a change
// of these definitions must be deliberate (update the sums here and docs/INTERFACES.md).
TEST(FusionMsgs, StateFusionDefinitionsArePinned) {
  EXPECT_STREQ(ros::message_traits::md5sum<fusion_msgs::InformationContribution>(),
               "bfde56b87440a3500f90c8d6b1e725ef");
  EXPECT_STREQ(ros::message_traits::md5sum<fusion_msgs::NodeEstimate>(),
               "9d646d211345d4fb7aca8be2e061ec90");
  EXPECT_STREQ(ros::message_traits::md5sum<fusion_msgs::NodeAccounting>(),
               "0434f8eabac99f13e4ca9d40fa4536f0");
}

TEST(FusionMsgs, SetPoseCarriesAStampedPose) {
  fusion_msgs::SetPose::Request req;
  req.pose.header.frame_id = "map";
  req.pose.pose.pose.position.x = 1.2;
  req.pose.pose.covariance[35] = 0.01;
  const auto r = roundTrip(req);
  EXPECT_EQ(r.pose.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(r.pose.pose.pose.position.x, 1.2);
  EXPECT_DOUBLE_EQ(r.pose.pose.covariance[35], 0.01);
}

}  // namespace
