#include "fusion_core/environment/octomap_output.h"

#include "fusion_core/environment/window_iterator.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fusion_core::environment {

void OctomapParams::validate(const std::string& where) const {
  if (!std::isfinite(z)) throw std::invalid_argument(where + "z must be finite");
}

std::unique_ptr<octomap::OcTree> buildOcTree(const GlobalMap& map, const OctomapParams& params) {
  return buildOcTree(map, params, map.knownBox());
}

std::unique_ptr<octomap::OcTree> buildOcTree(const GlobalMap& map, const OctomapParams& params,
                                             const CellBox& box) {
  params.validate("octomap: ");
  const GridGeometry& g = map.geometry();
  auto tree = std::make_unique<octomap::OcTree>(g.resolution());
  tree->setOccupancyThres(map.params().occupied_threshold);
  const CellBox cells = box.intersection(map.knownBox());
  if (cells.empty()) return tree;
  const double threshold = map.params().occupied_threshold;
  for (WindowIterator it(cells); !it.isPastEnd(); ++it) {
    const CellIndex c = *it;
    if (!map.known(c)) continue;
    const double b = map.belief(c);
    if (!params.include_free && b < threshold) continue;
    octomap::OcTreeKey key;
    if (!tree->coordToKeyChecked(g.centerX(c.x), g.centerY(c.y), params.z, key)) continue;
    tree->setNodeValue(key, static_cast<float>(std::log(b / (1.0 - b))), /*lazy_eval=*/true);
  }
  tree->updateInnerOccupancy();
  return tree;
}

namespace {

// As octomap_msgs' binaryMapToMsg / fullMapToMsg: id, binary, resolution, the tree's bytes.
OctomapPayload payloadOf(const octomap::OcTree& tree, bool binary) {
  OctomapPayload payload;
  payload.id = tree.getTreeType();
  payload.binary = binary;
  payload.resolution = tree.getResolution();
  std::stringstream stream;
  if (binary) {
    tree.writeBinaryData(stream);
  } else {
    tree.writeData(stream);
  }
  const std::string bytes = stream.str();
  payload.data.assign(bytes.begin(), bytes.end());
  return payload;
}

}  // namespace

OctomapPayload binaryPayload(const octomap::OcTree& tree) { return payloadOf(tree, true); }

OctomapPayload fullPayload(const octomap::OcTree& tree) { return payloadOf(tree, false); }

bool writeBinaryTree(octomap::OcTree& tree, const std::string& path) {
  return tree.writeBinary(path);
}

bool writeFullTree(const octomap::OcTree& tree, const std::string& path) {
  return tree.write(path);
}

}  // namespace fusion_core::environment
