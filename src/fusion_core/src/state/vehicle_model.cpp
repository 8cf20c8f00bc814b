#include "fusion_core/state/vehicle_model.h"

#include "fusion_core/state/state_types.h"

#include <cmath>
#include <limits>

namespace fusion_core {
namespace state {

Control controlFromWheelSpeeds(double v_left, double v_right, double wheel_separation) {
  Control u;
  u.speed = 0.5 * (v_left + v_right);
  u.turn_rate = (v_right - v_left) / wheel_separation;
  return u;
}

PlanarPose stepUnicycle(const PlanarPose& pose, const Control& u, double dt) {
  const double d = u.speed * dt;
  PlanarPose next;
  next.x = pose.x + d * std::cos(pose.theta);
  next.y = pose.y + d * std::sin(pose.theta);
  next.theta = wrapAngle(pose.theta + u.turn_rate * dt);
  return next;
}

bool ControlSchedule::add(double stamp, const Control& u) {
  if (!std::isfinite(stamp) || !std::isfinite(u.speed) || !std::isfinite(u.turn_rate)) {
    return false;
  }
  std::size_t pos = size_;
  while (pos > 0 && entries_[pos - 1].stamp > stamp) {
    --pos;
  }
  if (pos > 0 && entries_[pos - 1].stamp == stamp) {
    entries_[pos - 1].u = u;
    return true;
  }
  if (size_ == kCapacity) {
    if (pos == 0) {
      return true;  // older than everything kept: no prediction can need it any more
    }
    // Drop the oldest entry to make room.
    for (std::size_t i = 1; i < size_; ++i) {
      entries_[i - 1] = entries_[i];
    }
    --size_;
    --pos;
  }
  for (std::size_t i = size_; i > pos; --i) {
    entries_[i] = entries_[i - 1];
  }
  entries_[pos] = Entry{stamp, u};
  ++size_;
  return true;
}

Control ControlSchedule::at(double t) const {
  Control u;
  for (std::size_t i = 0; i < size_ && entries_[i].stamp <= t; ++i) {
    u = entries_[i].u;
  }
  return u;
}

double ControlSchedule::nextChangeAfter(double t) const {
  for (std::size_t i = 0; i < size_; ++i) {
    if (entries_[i].stamp > t) {
      return entries_[i].stamp;
    }
  }
  return std::numeric_limits<double>::infinity();
}

void ControlSchedule::discardBefore(double t) {
  // Keep the last entry with stamp <= t: it is the control active at t.
  std::size_t first = 0;
  while (first + 1 < size_ && entries_[first + 1].stamp <= t) {
    ++first;
  }
  if (first == 0) {
    return;
  }
  for (std::size_t i = first; i < size_; ++i) {
    entries_[i - first] = entries_[i];
  }
  size_ -= first;
}

}  // namespace state
}  // namespace fusion_core
