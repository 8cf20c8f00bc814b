#include "robot_sim/grid/angular_shadow.h"

#include <algorithm>

namespace robot_sim {
namespace {
// Intervals closer than this are merged: adjacent cells share corner directions exactly in
// theory but not in floating point.
constexpr double kMergeGap = 1e-9;
}  // namespace

bool AngularShadow::covers(double a, double b) const {
  a = std::max(a, low_);
  b = std::min(b, high_);
  if (a > b) return true;  // nothing of it is watched
  for (const auto& iv : intervals_) {
    if (iv.first - kMergeGap <= a && b <= iv.second + kMergeGap) return true;
    if (iv.first > a) break;
  }
  return false;
}

void AngularShadow::add(double a, double b) {
  a = std::max(a, low_);
  b = std::min(b, high_);
  if (a > b) return;
  std::vector<std::pair<double, double>> merged;
  merged.reserve(intervals_.size() + 1);
  bool placed = false;
  for (const auto& iv : intervals_) {
    if (iv.second + kMergeGap < a) {
      merged.push_back(iv);
    } else if (b + kMergeGap < iv.first) {
      if (!placed) {
        merged.emplace_back(a, b);
        placed = true;
      }
      merged.push_back(iv);
    } else {
      a = std::min(a, iv.first);
      b = std::max(b, iv.second);
    }
  }
  if (!placed) merged.emplace_back(a, b);
  std::sort(merged.begin(), merged.end());
  intervals_ = std::move(merged);
}

}  // namespace robot_sim
