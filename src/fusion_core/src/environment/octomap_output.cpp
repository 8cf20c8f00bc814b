#include "fusion_core/environment/octomap_output.h"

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
  for (std::int32_t y = cells.min.y; y <= cells.max.y; ++y) {
    for (std::int32_t x = cells.min.x; x <= cells.max.x; ++x) {
      const CellIndex c{x, y};
      if (!map.known(c)) continue;
      const double b = map.belief(c);
      if (!params.include_free && b < threshold) continue;
      octomap::OcTreeKey key;
      if (!tree->coordToKeyChecked(g.centerX(x), g.centerY(y), params.z, key)) continue;
      tree->setNodeValue(key, static_cast<float>(std::log(b / (1.0 - b))), /*lazy_eval=*/true);
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

OctomapPayload binaryPayload(const octomap::OcTree& tree) {
  // As octomap_msgs::binaryMapToMsg: id, binary, resolution, writeBinaryData bytes.
  OctomapPayload payload;
  payload.id = tree.getTreeType();
  payload.binary = true;
  payload.resolution = tree.getResolution();
  std::stringstream stream;
  tree.writeBinaryData(stream);
  const std::string bytes = stream.str();
  payload.data.assign(bytes.begin(), bytes.end());
  return payload;
}

bool writeBinaryTree(octomap::OcTree& tree, const std::string& path) {
  return tree.writeBinary(path);
}

}  // namespace fusion_core::environment
