#pragma once
// Keeps simulated time at a chosen multiple of wall time. wait(t) sleeps until the wall
// clock has caught up with simulated time t at the real-time factor; a factor of 0 never
// sleeps (as fast as the machine goes). When the simulation falls more than `max_lag`
// wall seconds behind, the pacer re-anchors instead of racing to catch up.

#include <chrono>

namespace robot_sim {

class RealTimePacer {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RealTimePacer(double real_time_factor, double max_lag = 0.5);

  // Starts counting at simulated time t.
  void start(double t);
  // Sleeps as needed; returns false if the simulation lagged and the pacer re-anchored.
  bool wait(double t);
  // Simulated seconds per wall second since start().
  double achievedFactor(double t) const;
  double factor() const { return factor_; }
  unsigned long long lags() const { return lags_; }

 private:
  double factor_, max_lag_;
  Clock::time_point wall_start_, anchor_wall_;
  double sim_start_ = 0.0, anchor_sim_ = 0.0;
  unsigned long long lags_ = 0;
};

}  // namespace robot_sim
