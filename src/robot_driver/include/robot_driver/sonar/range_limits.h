#pragma once
// REP-117 semantics of a sonar reading: +Inf for no echo within the range, -Inf for an echo
// inside the dead zone, otherwise the range. Echoes beyond the configured maximum range
// are reported as no detection (+Inf) and counted: the board should not produce them.

#include <limits>

namespace robot_driver {
namespace sonar {

enum class RangeClass { kValid, kNoEcho, kTooClose, kTooFar };

inline RangeClass classifyRange(bool echo, double range, double min_range, double max_range) {
  if (!echo) return RangeClass::kNoEcho;
  if (range < min_range) return RangeClass::kTooClose;
  if (range > max_range) return RangeClass::kTooFar;
  return RangeClass::kValid;
}

inline float rep117Range(RangeClass c, double range) {
  switch (c) {
    case RangeClass::kValid:
      return static_cast<float>(range);
    case RangeClass::kTooClose:
      return -std::numeric_limits<float>::infinity();
    case RangeClass::kNoEcho:
    case RangeClass::kTooFar:
      break;
  }
  return std::numeric_limits<float>::infinity();
}

}  // namespace sonar
}  // namespace robot_driver
