#pragma once
// Discrete events in simulated time. Periodic events fire at phase + k * period exactly (no
// accumulated rounding); events at the same instant run by priority, then in the order they
// were scheduled, so a run is reproducible.

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace robot_sim {

class EventQueue {
 public:
  using Action = std::function<void(double)>;

  void at(double t, int priority, Action action);
  // Throws std::invalid_argument for a non-positive period.
  void every(double phase, double period, int priority, Action action);

  double nextTime() const {
    return queue_.empty() ? std::numeric_limits<double>::infinity() : queue_.top().t;
  }
  // Runs the earliest event (and reschedules it if periodic).
  void runNext();
  bool empty() const { return queue_.empty(); }

 private:
  struct Entry {
    double t;
    int priority;
    uint64_t sequence;
    std::size_t action;
    uint64_t k;  // occurrence of a periodic event
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.t != b.t) return a.t > b.t;
      if (a.priority != b.priority) return a.priority > b.priority;
      return a.sequence > b.sequence;
    }
  };
  struct Slot {
    Action action;
    bool periodic;
    double phase, period;
  };
  void push(double t, int priority, std::size_t action, uint64_t k);

  std::priority_queue<Entry, std::vector<Entry>, Later> queue_;
  std::deque<Slot> slots_;  // stable references: an action may schedule more events
  uint64_t sequence_ = 0;
};

}  // namespace robot_sim
