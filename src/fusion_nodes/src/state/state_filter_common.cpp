// The filters of appendix D variant B: each node its own layout, (x, y, theta) exchanged.
#include "state_filter_impl.h"

namespace fusion_nodes {

std::unique_ptr<StateFilter> makeCommonFilter(const FilterSpec& spec) {
  namespace fc = fusion_core::state;
  return state_filter_impl::makeFor<3, fc::CompassLayout, fc::CommonLayout, fc::OdometerLayout>(
      spec);
}

}  // namespace fusion_nodes
