// The messages must be wire-compatible with upstream octomap_msgs (rviz's OctoMap plugin,
// octomap_server clients): same md5 sums, and conversions.h round trips an OcTree.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <octomap_msgs/BoundingBoxQuery.h>
#include <octomap_msgs/GetOctomap.h>
#include <octomap_msgs/Octomap.h>
#include <octomap_msgs/OctomapWithPose.h>
#include <octomap_msgs/conversions.h>

#include <memory>
#include <string>

namespace {

// The sums of the upstream octomap_msgs 0.3.x definitions.
TEST(OctomapMsgs, Md5SumsMatchUpstream) {
  EXPECT_EQ(std::string(ros::message_traits::md5sum<octomap_msgs::Octomap>()),
            "9a45536b45c5e409cd49f04bb2d9999f");
  EXPECT_EQ(std::string(ros::message_traits::md5sum<octomap_msgs::OctomapWithPose>()),
            "20b380aca6a508a657e95526cddaf618");
  EXPECT_EQ(std::string(ros::service_traits::md5sum<octomap_msgs::GetOctomap>()),
            "be9d2869d24fe40d6bc21ac21f6bb2c5");
  EXPECT_EQ(std::string(ros::service_traits::md5sum<octomap_msgs::BoundingBoxQuery>()),
            "93aa3d73b866f04880927745f4aab303");
  EXPECT_EQ(std::string(ros::message_traits::datatype<octomap_msgs::Octomap>()),
            "octomap_msgs/Octomap");
}

octomap::OcTree sampleTree() {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(1.05f, 2.05f, 0.05f), true);
  tree.updateNode(octomap::point3d(-0.35f, 0.45f, 0.05f), false);
  return tree;
}

TEST(OctomapMsgs, BinaryRoundTripKeepsOccupiedAndFree) {
  const octomap::OcTree tree = sampleTree();
  octomap_msgs::Octomap msg;
  ASSERT_TRUE(octomap_msgs::binaryMapToMsg(tree, msg));
  EXPECT_TRUE(msg.binary);
  EXPECT_EQ(msg.id, "OcTree");
  EXPECT_DOUBLE_EQ(msg.resolution, 0.1);
  EXPECT_FALSE(msg.data.empty());

  std::unique_ptr<octomap::AbstractOcTree> back(octomap_msgs::msgToMap(msg));
  auto* octree = dynamic_cast<octomap::OcTree*>(back.get());
  ASSERT_NE(octree, nullptr);
  const auto* occupied = octree->search(1.05, 2.05, 0.05);
  const auto* free = octree->search(-0.35, 0.45, 0.05);
  ASSERT_NE(occupied, nullptr);
  ASSERT_NE(free, nullptr);
  EXPECT_TRUE(octree->isNodeOccupied(occupied));
  EXPECT_FALSE(octree->isNodeOccupied(free));
  EXPECT_EQ(octree->search(5.0, 5.0, 0.05), nullptr);
}

TEST(OctomapMsgs, FullRoundTripKeepsLogOdds) {
  const octomap::OcTree tree = sampleTree();
  octomap_msgs::Octomap msg;
  ASSERT_TRUE(octomap_msgs::fullMapToMsg(tree, msg));
  EXPECT_FALSE(msg.binary);
  std::unique_ptr<octomap::AbstractOcTree> back(octomap_msgs::msgToMap(msg));
  auto* octree = dynamic_cast<octomap::OcTree*>(back.get());
  ASSERT_NE(octree, nullptr);
  EXPECT_FLOAT_EQ(octree->search(1.05, 2.05, 0.05)->getLogOdds(),
                  tree.search(1.05, 2.05, 0.05)->getLogOdds());
}

TEST(OctomapMsgs, BadMessagesGiveNoTree) {
  octomap_msgs::Octomap msg;
  msg.binary = true;
  msg.id = "OcTree";
  msg.resolution = 0.0;
  EXPECT_EQ(octomap_msgs::msgToMap(msg), nullptr);
  msg.resolution = 0.1;
  msg.id = "NoSuchTree";
  EXPECT_EQ(octomap_msgs::msgToMap(msg), nullptr);
}

}  // namespace
