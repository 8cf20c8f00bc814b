#include "robot_sim/sim/event_queue.h"

#include <cmath>
#include <stdexcept>

namespace robot_sim {

void EventQueue::push(double t, int priority, std::size_t action, uint64_t k) {
  queue_.push({t, priority, sequence_++, action, k});
}

void EventQueue::at(double t, int priority, Action action) {
  slots_.push_back({std::move(action), false, 0.0, 0.0});
  push(t, priority, slots_.size() - 1, 0);
}

void EventQueue::every(double phase, double period, int priority, Action action) {
  if (!(period > 0.0) || !std::isfinite(period) || !std::isfinite(phase))
    throw std::invalid_argument("a periodic event needs a finite positive period");
  slots_.push_back({std::move(action), true, phase, period});
  push(phase, priority, slots_.size() - 1, 0);
}

void EventQueue::runNext() {
  if (queue_.empty()) return;
  const Entry e = queue_.top();
  queue_.pop();
  const Slot& slot = slots_[e.action];
  if (slot.periodic)
    push(slot.phase + static_cast<double>(e.k + 1) * slot.period, e.priority, e.action, e.k + 1);
  slot.action(e.t);
}

}  // namespace robot_sim
