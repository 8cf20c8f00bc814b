// Conversions between OctoMap trees and octomap_msgs/Octomap, with the function names and
// semantics of the upstream octomap_msgs/conversions.h, so code written against upstream
// builds here unchanged:
//   binaryMapToMsg / fullMapToMsg          tree -> message (id = tree type, resolution, data)
//   binaryMapToMsgData / fullMapToMsgData  tree -> payload only
//   binaryMsgToMap / fullMsgToMap / msgToMap  message -> new tree (nullptr on failure; the
//                                          caller owns it)
// Header-only over the OctoMap library: link ${OCTOMAP_LIBRARIES}.
#pragma once

#include <octomap/AbstractOcTree.h>
#include <octomap/AbstractOccupancyOcTree.h>
#include <octomap/OcTree.h>
#include <octomap_msgs/Octomap.h>

#include <sstream>
#include <string>
#include <vector>

namespace octomap_msgs {

namespace detail {

inline std::string toString(const std::vector<int8_t>& data) {
  return std::string(data.begin(), data.end());
}

inline void fromString(const std::string& bytes, std::vector<int8_t>& data) {
  data.assign(bytes.begin(), bytes.end());
}

}  // namespace detail

// A binary message holds only free/occupied; any occupancy tree type can be rebuilt from it.
inline octomap::AbstractOcTree* binaryMsgToMap(const Octomap& msg) {
  if (!msg.binary || !(msg.resolution > 0.0)) {
    return nullptr;
  }
  octomap::AbstractOcTree* tree = octomap::AbstractOcTree::createTree(msg.id, msg.resolution);
  auto* occupancy = dynamic_cast<octomap::AbstractOccupancyOcTree*>(tree);
  if (occupancy == nullptr) {
    delete tree;
    return nullptr;
  }
  std::stringstream stream(detail::toString(msg.data));
  if (!occupancy->readBinaryData(stream)) {
    delete tree;
    return nullptr;
  }
  return tree;
}

// A full message holds the tree type's own serialisation (occupancy log-odds and more).
inline octomap::AbstractOcTree* fullMsgToMap(const Octomap& msg) {
  if (msg.binary) {
    return nullptr;
  }
  octomap::AbstractOcTree* tree = octomap::AbstractOcTree::createTree(msg.id, msg.resolution);
  if (tree == nullptr) {
    return nullptr;
  }
  std::stringstream stream(detail::toString(msg.data));
  if (!tree->readData(stream)) {
    delete tree;
    return nullptr;
  }
  return tree;
}

inline octomap::AbstractOcTree* msgToMap(const Octomap& msg) {
  return msg.binary ? binaryMsgToMap(msg) : fullMsgToMap(msg);
}

template <class OctomapT>
bool binaryMapToMsgData(const OctomapT& octomap, std::vector<int8_t>& mapData) {
  std::stringstream stream;
  if (!octomap.writeBinaryData(stream)) {
    return false;
  }
  detail::fromString(stream.str(), mapData);
  return true;
}

template <class OctomapT>
bool fullMapToMsgData(const OctomapT& octomap, std::vector<int8_t>& mapData) {
  std::stringstream stream;
  if (!octomap.writeData(stream)) {
    return false;
  }
  detail::fromString(stream.str(), mapData);
  return true;
}

template <class OctomapT>
bool binaryMapToMsg(const OctomapT& octomap, Octomap& msg) {
  msg.resolution = octomap.getResolution();
  msg.id = octomap.getTreeType();
  msg.binary = true;
  return binaryMapToMsgData(octomap, msg.data);
}

template <class OctomapT>
bool fullMapToMsg(const OctomapT& octomap, Octomap& msg) {
  msg.resolution = octomap.getResolution();
  msg.id = octomap.getTreeType();
  msg.binary = false;
  return fullMapToMsgData(octomap, msg.data);
}

}  // namespace octomap_msgs
