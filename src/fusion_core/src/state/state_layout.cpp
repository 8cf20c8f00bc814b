#include "fusion_core/state/state_layout.h"

namespace fusion_core {
namespace state {

const char* layoutName(LayoutId id) {
  switch (id) {
    case LayoutId::kCommon:
      return "common";
    case LayoutId::kThesisShared:
      return "thesis_shared";
    case LayoutId::kVelocity:
      return "velocity";
    case LayoutId::kCompass:
      return "compass";
    case LayoutId::kOdometer:
      return "odometer";
    case LayoutId::kUnknown:
    default:
      return "unknown";
  }
}

}  // namespace state
}  // namespace fusion_core
