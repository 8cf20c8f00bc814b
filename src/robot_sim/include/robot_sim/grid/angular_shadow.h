#pragma once
// The set of directions, seen from a sensor, that nearer cells already block. A cone walk in
// order of distance adds every occupied cell it meets; a farther cell whose whole angular
// extent is in the set is hidden. Angles are relative to the beam axis, in radians.

#include <utility>
#include <vector>

namespace robot_sim {

class AngularShadow {
 public:
  AngularShadow(double low, double high) : low_(low), high_(high) {}

  // True when [a, b] (clipped to the watched range) is entirely in shadow.
  bool covers(double a, double b) const;
  void add(double a, double b);
  // True when the whole watched range [low, high] is in shadow.
  bool full() const { return covers(low_, high_); }

 private:
  double low_, high_;
  std::vector<std::pair<double, double>> intervals_;  // sorted, disjoint
};

}  // namespace robot_sim
