#include "robot_sim/sim/real_time_pacer.h"

#include <thread>

namespace robot_sim {

RealTimePacer::RealTimePacer(double real_time_factor, double max_lag)
    : factor_(real_time_factor > 0.0 ? real_time_factor : 0.0), max_lag_(max_lag) {
  start(0.0);
}

void RealTimePacer::start(double t) {
  wall_start_ = anchor_wall_ = Clock::now();
  sim_start_ = anchor_sim_ = t;
}

bool RealTimePacer::wait(double t) {
  if (factor_ <= 0.0) return true;
  const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>((t - anchor_sim_) / factor_));
  const auto now = Clock::now();
  if (now - due > std::chrono::duration<double>(max_lag_)) {
    anchor_wall_ = now;
    anchor_sim_ = t;
    ++lags_;
    return false;
  }
  if (due > now) std::this_thread::sleep_until(due);
  return true;
}

double RealTimePacer::achievedFactor(double t) const {
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  return wall > 0.0 ? (t - sim_start_) / wall : 0.0;
}

}  // namespace robot_sim
