#pragma once
// The differential-drive (unicycle) vehicle model of the thesis (3.10, 3.79, 3.80).
//
// Sign convention: REP-103, theta counter-clockwise from the map x axis, so a left turn has the
// right wheel faster: theta_dot = (v_r - v_l) / b. The thesis prints (v_izq - v_der) / b with
// the same x_dot = V cos(theta), y_dot = V sin(theta); that is the opposite (clockwise) sense.
// No result depends on it, because the filter takes the control as (V, omega) directly.

#include <array>
#include <cstddef>

namespace fusion_core {
namespace state {

// Demanded speed V (m/s, forward) and turn rate omega (rad/s, CCW): u = [V, gamma] of (3.79).
struct Control {
  double speed = 0.0;
  double turn_rate = 0.0;
};

// REP-103: omega = (v_right - v_left) / wheel_separation.
Control controlFromWheelSpeeds(double v_left, double v_right, double wheel_separation);

// One Euler step of (3.80): x += D cos(theta), y += D sin(theta), theta += omega dt, with
// D = V dt. Heading is wrapped to (-pi, pi].
struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};
PlanarPose stepUnicycle(const PlanarPose& pose, const Control& u, double dt);

// Time-stamped control inputs, kept so that a prediction across several control changes is
// done piecewise (thesis 3.4.1, Fig. 3-4: several u per observation period). Fixed capacity:
// the oldest entries are dropped once they are no longer needed.
class ControlSchedule {
 public:
  static constexpr std::size_t kCapacity = 64;

  // Control u holds from stamp on. Out-of-order stamps are inserted in order; a stamp equal
  // to an existing one replaces it. Returns false for a non-finite stamp or input.
  bool add(double stamp, const Control& u);

  // The control active at time t (the last one with stamp <= t; zero before the first).
  Control at(double t) const;

  // The first control change strictly after t, or +inf.
  double nextChangeAfter(double t) const;

  // Drops entries not needed for predictions starting at or after t.
  void discardBefore(double t);

  std::size_t size() const { return size_; }
  bool full() const { return size_ == kCapacity; }
  // Stamp of the i-th kept entry (in time order), i < size().
  double stamp(std::size_t i) const { return entries_[i].stamp; }

 private:
  struct Entry {
    double stamp;
    Control u;
  };
  std::array<Entry, kCapacity> entries_{};
  std::size_t size_ = 0;
};

}  // namespace state
}  // namespace fusion_core
