#include "fusion_core/environment/octomap_output.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>

namespace fusion_core::environment {
namespace {

GlobalMap randomMap() {
  GlobalMap map(GridGeometry(0.1), GlobalMapParams{});
  map.addSensor("sonar");
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> lr(-3.0f, 3.0f);
  std::bernoulli_distribution observed(0.6);
  for (int y = -20; y < 25; ++y) {
    for (int x = -30; x < 15; ++x) {
      if (observed(rng)) map.setMessage("sonar", {x, y}, lr(rng));
    }
  }
  return map;
}

// A fresh file name ending in `suffix` (".bt", ".ot": OctoMap picks the format by it).
std::string temporaryPath(const std::string& suffix) {
  std::string path = "/tmp/fusion_octomap_XXXXXX" + suffix;
  const int fd = mkstemps(path.data(), static_cast<int>(suffix.size()));
  if (fd >= 0) close(fd);
  return fd >= 0 ? path : std::string();
}

// The tree read back from a payload's bytes (binary or full).
void readPayload(const OctomapPayload& payload, octomap::OcTree& tree) {
  std::stringstream in;
  in.write(reinterpret_cast<const char*>(payload.data.data()),
           static_cast<std::streamsize>(payload.data.size()));
  if (payload.binary) {
    tree.readBinaryData(in);
  } else {
    tree.readData(in);
  }
}

TEST(OctomapOutput, OneVoxelPerKnownCellWithTheCellsBelief) {
  const GlobalMap map = randomMap();
  OctomapParams params;
  params.z = 0.25;
  const auto tree = buildOcTree(map, params);
  ASSERT_TRUE(tree);
  EXPECT_DOUBLE_EQ(tree->getResolution(), 0.1);
  EXPECT_EQ(tree->getTreeType(), "OcTree");
  std::size_t known = 0;
  for (int y = -20; y < 25; ++y) {
    for (int x = -30; x < 15; ++x) {
      const double cx = map.geometry().centerX(x), cy = map.geometry().centerY(y);
      const octomap::OcTreeNode* node = tree->search(cx, cy, params.z);
      if (!map.known({x, y})) {
        EXPECT_EQ(node, nullptr);
        continue;
      }
      ++known;
      ASSERT_NE(node, nullptr) << x << "," << y;
      const double b = map.belief({x, y});
      // OctoMap clamps log-odds to its [0.1192, 0.971] band.
      const double expected =
          std::clamp(b, tree->getClampingThresMin(), tree->getClampingThresMax());
      EXPECT_NEAR(node->getOccupancy(), expected, 1e-4);
      EXPECT_EQ(tree->isNodeOccupied(node), b >= 0.64);
      EXPECT_EQ(tree->search(cx, cy, params.z + 0.1), nullptr);  // a single layer
    }
  }
  EXPECT_EQ(tree->getNumLeafNodes(), known);
}

TEST(OctomapOutput, OccupiedOnlyWhenFreeCellsExcluded) {
  const GlobalMap map = randomMap();
  OctomapParams params;
  params.include_free = false;
  const auto tree = buildOcTree(map, params);
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    EXPECT_TRUE(tree->isNodeOccupied(*it));
  }
  EXPECT_GT(tree->getNumLeafNodes(), 100u);
}

TEST(OctomapOutput, BtFileAndMessagePayloadRoundTripToTheGrid) {
  const GlobalMap map = randomMap();
  const auto tree = buildOcTree(map, OctomapParams{});
  const std::string path = temporaryPath(".bt");
  ASSERT_FALSE(path.empty());
  ASSERT_TRUE(writeBinaryTree(*tree, path));
  octomap::OcTree loaded(0.1);
  ASSERT_TRUE(loaded.readBinary(path));
  std::remove(path.c_str());

  // The payload is exactly writeBinaryData's bytes, and octomap reads it back.
  const OctomapPayload payload = binaryPayload(*tree);
  EXPECT_EQ(payload.id, "OcTree");
  EXPECT_TRUE(payload.binary);
  EXPECT_DOUBLE_EQ(payload.resolution, 0.1);
  std::stringstream reference;
  tree->writeBinaryData(reference);
  const std::string bytes = reference.str();
  ASSERT_EQ(payload.data.size(), bytes.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), payload.data.begin(),
                         [](char a, std::int8_t b) { return a == static_cast<char>(b); }));
  octomap::OcTree from_message(payload.resolution);
  readPayload(payload, from_message);

  int occupied = 0;
  for (const octomap::OcTree* t : {&loaded, &from_message}) {
    for (int y = -20; y < 25; ++y) {
      for (int x = -30; x < 15; ++x) {
        const octomap::OcTreeNode* node =
            t->search(map.geometry().centerX(x), map.geometry().centerY(y), 0.0);
        if (!map.known({x, y})) {
          EXPECT_EQ(node, nullptr);
          continue;
        }
        ASSERT_NE(node, nullptr);
        const bool grid_occupied = map.belief({x, y}) >= 0.64;
        EXPECT_EQ(t->isNodeOccupied(node), grid_occupied) << x << "," << y;
        occupied += grid_occupied;
      }
    }
  }
  EXPECT_GT(occupied, 200);
}

TEST(OctomapOutput, OtFileAndFullPayloadKeepTheBeliefs) {
  const GlobalMap map = randomMap();
  const auto tree = buildOcTree(map, OctomapParams{});
  const std::string path = temporaryPath(".ot");
  ASSERT_FALSE(path.empty());
  ASSERT_TRUE(writeFullTree(*tree, path));
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(path));
  std::remove(path.c_str());
  auto* loaded = dynamic_cast<octomap::OcTree*>(read.get());
  ASSERT_NE(loaded, nullptr);

  const OctomapPayload payload = fullPayload(*tree);
  EXPECT_EQ(payload.id, "OcTree");
  EXPECT_FALSE(payload.binary);
  EXPECT_DOUBLE_EQ(payload.resolution, 0.1);
  octomap::OcTree from_message(payload.resolution);
  readPayload(payload, from_message);

  int between = 0;  // beliefs that a maximum-likelihood (.bt) tree would lose
  const octomap::OcTree* const trees[] = {loaded, &from_message};
  for (const octomap::OcTree* t : trees) {
    ASSERT_EQ(t->getNumLeafNodes(), tree->getNumLeafNodes());
    for (int y = -20; y < 25; ++y) {
      for (int x = -30; x < 15; ++x) {
        if (!map.known({x, y})) continue;
        const octomap::OcTreeNode* node =
            t->search(map.geometry().centerX(x), map.geometry().centerY(y), 0.0);
        ASSERT_NE(node, nullptr);
        const double b = map.belief({x, y});
        EXPECT_NEAR(node->getOccupancy(),
                    std::clamp(b, tree->getClampingThresMin(), tree->getClampingThresMax()), 1e-4)
            << x << "," << y;
        between += b > 0.2 && b < 0.8;
      }
    }
  }
  EXPECT_GT(between, 100);
}

TEST(OctomapOutput, EmptyMapGivesAnEmptyTree) {
  GlobalMap map(GridGeometry(0.1), GlobalMapParams{});
  const auto tree = buildOcTree(map, OctomapParams{});
  EXPECT_EQ(tree->size(), 0u);
  EXPECT_THROW(buildOcTree(map, OctomapParams{NAN, true}), std::invalid_argument);
}

}  // namespace
}  // namespace fusion_core::environment
