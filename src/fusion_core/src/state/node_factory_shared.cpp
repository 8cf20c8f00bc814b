// Appendix D variant A: every node carries and exchanges the 6 shared states.
#include "node_factory_impl.h"

namespace fusion_core {
namespace state {

template <>
std::unique_ptr<FusionNode<6>> makeNode<6>(const NodeSpec& spec) {
  return node_factory::make<6, SharedLayout, SharedLayout, SharedLayout>(spec);
}

}  // namespace state
}  // namespace fusion_core
