// Robots whose odometry gives a twist: (x, y, theta, v, omega) exchanged.
#include "node_factory_impl.h"

namespace fusion_core {
namespace state {

template <>
std::unique_ptr<FusionNode<5>> makeNode<5>(const NodeSpec& spec) {
  return node_factory::make<5, void, VelocityLayout, void>(spec);
}

}  // namespace state
}  // namespace fusion_core
