#include "fusion_nodes/state/selector_output.h"

#include <gtest/gtest.h>

#include <boost/make_shared.hpp>

#include "fusion_nodes/planar_pose_conversions.h"

namespace fusion_nodes {
namespace {

fusion_msgs::NodeEstimate::ConstPtr estimate(
    const std::string& node, double stamp, double x, double variance,
    std::uint8_t status = fusion_msgs::NodeEstimate::STATUS_OK) {
  auto m = boost::make_shared<fusion_msgs::NodeEstimate>();
  m->header.stamp.fromSec(stamp);
  m->header.frame_id = "map";
  m->node = node;
  m->status = status;
  m->pose =
      toPoseWithCovariance(Eigen::Vector3d(x, 0.0, 0.0), Eigen::Matrix3d::Identity() * variance);
  return m;
}

TEST(SelectorOutput, PublishesTheMostPreciseEstimateOncePerNewStamp) {
  SelectorParams p;
  p.base_frame = "base_footprint";
  SelectorOutput out(p);
  EXPECT_FALSE(out.next());  // nothing offered yet
  EXPECT_EQ(out.offer(estimate("odometry", 10.0, 1.0, 0.5)), SelectorOutput::Offer::kAccepted);
  EXPECT_EQ(out.offer(estimate("beacons", 10.0, 2.0, 0.01)), SelectorOutput::Offer::kAccepted);
  auto o = out.next();
  ASSERT_TRUE(o);
  EXPECT_EQ(o->best->node, "beacons");
  EXPECT_TRUE(o->newer);
  EXPECT_DOUBLE_EQ(o->mean.x(), 2.0);
  EXPECT_DOUBLE_EQ(o->pose.pose.pose.position.x, 2.0);
  EXPECT_EQ(o->pose.header.frame_id, "map");
  EXPECT_EQ(o->odometry.child_frame_id, "base_footprint");
  EXPECT_DOUBLE_EQ(o->odometry.twist.covariance[35], 1e6);  // the twist is unknown
  EXPECT_NEAR(o->pose.pose.covariance[0], 0.01, 1e-12);
  // The same estimate again is not a new output.
  EXPECT_FALSE(out.next());
  EXPECT_EQ(out.offer(estimate("beacons", 10.1, 2.1, 0.01)), SelectorOutput::Offer::kAccepted);
  o = out.next();
  ASSERT_TRUE(o);
  EXPECT_DOUBLE_EQ(o->pose.header.stamp.toSec(), 10.1);
  EXPECT_EQ(out.published(), 2u);
  EXPECT_EQ(out.selectedNode(), "beacons");
}

TEST(SelectorOutput, CountsFailedAndRejectsBadEstimates) {
  SelectorOutput out{SelectorParams{}};
  EXPECT_EQ(out.offer(estimate("a", 1.0, 0.0, 0.1, fusion_msgs::NodeEstimate::STATUS_FAILED)),
            SelectorOutput::Offer::kFailed);
  EXPECT_EQ(out.failed(), 1u);
  EXPECT_EQ(out.offer(estimate("a", 1.0, 0.0, -1.0)), SelectorOutput::Offer::kRejected);
  EXPECT_FALSE(out.next());
}

TEST(SelectorOutput, RestartAcceptsOlderEstimatesAfterSetPose) {
  SelectorOutput out{SelectorParams{}};
  out.offer(estimate("a", 5.0, 0.0, 0.1));
  ASSERT_TRUE(out.next());
  out.restart();
  out.offer(estimate("a", 4.0, 3.0, 0.1));
  const auto o = out.next();
  ASSERT_TRUE(o);
  EXPECT_DOUBLE_EQ(o->mean.x(), 3.0);
}

TEST(SelectorParams, ReadsAndChecksTheYamlFile) {
  const YAML::Node good = YAML::Load("rate: 2.0\nrule: bhattacharyya\nframe_id: world\n");
  const SelectorParams p =
      readSelectorParams(YamlParamSource(good, "/fusion/best_estimate_selector"));
  EXPECT_DOUBLE_EQ(p.rate, 2.0);
  EXPECT_EQ(p.rule, fusion_core::state::EstimateSelection::kBhattacharyya);
  EXPECT_EQ(p.map_frame, "world");
  EXPECT_THROW(readSelectorParams(YamlParamSource(YAML::Load("rate: 0"), "s")), std::runtime_error);
  EXPECT_THROW(readSelectorParams(YamlParamSource(YAML::Load("rule: best"), "s")),
               std::runtime_error);
}

}  // namespace
}  // namespace fusion_nodes
