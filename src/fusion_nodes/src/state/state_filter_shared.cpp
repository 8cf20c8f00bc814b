// The filters of appendix D variant A: every node carries and exchanges the 6 shared states.
#include "state_filter_impl.h"

namespace fusion_nodes {

std::unique_ptr<StateFilter> makeThesisSharedFilter(const FilterSpec& spec) {
  namespace fc = fusion_core::state;
  return state_filter_impl::makeFor<6, fc::SharedLayout, fc::SharedLayout, fc::SharedLayout>(spec);
}

}  // namespace fusion_nodes
