// The global map as an OctoMap (liboctomap): one layer of voxels at height z, at the map's
// resolution, one voxel per known cell (at the cell centre), log-odds = logit(belief). The tree's
// occupancy threshold is the map's occupied threshold, so OctoMap's isNodeOccupied() and its
// binary (.bt, maximum-likelihood) form agree with the grid; the full form (.ot, octomap_full)
// keeps the beliefs. Also the payload of
// octomap_msgs/Octomap exactly as octomap_msgs::binaryMapToMsg fills it (id = tree type
// "OcTree", binary = true, resolution, data = OcTree::writeBinaryData bytes), so the ROS side
// only copies bytes. Cell centres map to distinct voxels when the grid origin is a multiple of
// the resolution (the default origin 0 is).
#pragma once

#include "fusion_core/environment/global_map.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace fusion_core::environment {

struct OctomapParams {
  double z = 0.0;            // m, height of the layer's voxel centres
  bool include_free = true;  // also insert known free / uncertain cells (else occupied only)

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

struct OctomapPayload {
  std::string id;  // "OcTree"
  bool binary = true;
  double resolution = 0.0;
  std::vector<std::int8_t> data;
};

std::unique_ptr<octomap::OcTree> buildOcTree(const GlobalMap& map, const OctomapParams& params);
// Only the cells of a box (clipped to the map's known cells).
std::unique_ptr<octomap::OcTree> buildOcTree(const GlobalMap& map, const OctomapParams& params,
                                             const CellBox& box);

OctomapPayload binaryPayload(const octomap::OcTree& tree);
// As octomap_msgs::fullMapToMsg (octomap_full): binary = false, data = OcTree::writeData bytes,
// which keep each voxel's log-odds (the belief), not only occupied / free.
OctomapPayload fullPayload(const octomap::OcTree& tree);
// Writes a .bt (OcTree::writeBinary, maximum likelihood); false if it cannot be written.
bool writeBinaryTree(octomap::OcTree& tree, const std::string& path);
// Writes a .ot (OcTree::write: the full tree with its log-odds); false if it cannot be written.
bool writeFullTree(const octomap::OcTree& tree, const std::string& path);

}  // namespace fusion_core::environment
