// Appendix D variant B and the unicycle: each node its own layout, (x, y, theta) exchanged.
#include "node_factory_impl.h"

namespace fusion_core {
namespace state {

template <>
std::unique_ptr<FusionNode<3>> makeNode<3>(const NodeSpec& spec) {
  return node_factory::make<3, CompassLayout, CommonLayout, OdometerLayout>(spec);
}

}  // namespace state
}  // namespace fusion_core
