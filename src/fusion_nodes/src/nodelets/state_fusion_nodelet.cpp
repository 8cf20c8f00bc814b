// A state-fusion node as a nodelet: one per state logical sensor, in the shared manager
// (launch/state_fusion.launch). The node is fusion_nodes::StateFusionNode.
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "../state_node/state_fusion_node.h"

namespace fusion_nodes {

class StateFusionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // Single-threaded handles: the node's callbacks run one at a time.
    try {
      node_ = std::make_unique<StateFusionNode>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }

  std::unique_ptr<StateFusionNode> node_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::StateFusionNodelet, nodelet::Nodelet)
