#pragma once
// The navigator's safety zones inside the local map (thesis 5.3.4, Fig. 5-32): the safety
// circle, centred where the local map was taken, whose exit is the moment to ask for a new
// local map and path; and the manoeuvre corridor around the path, where motion errors are
// allowed because it is kept free of objects.

#include "planner_quadtree/core/navigation/path_geometry.h"
#include "planner_quadtree/core/roadmap/visibility.h"

#include <string>
#include <vector>

namespace planner_quadtree {

struct SafetyZonesConfig {
  double safety_radius = 1.0;         // m, inside the 2.5 m local window
  double corridor_half_width = 0.15;  // m, beyond the robot's half size on each side
};

std::string validateSafetyZonesConfig(const SafetyZonesConfig& c);

class SafetyZones {
 public:
  explicit SafetyZones(const SafetyZonesConfig& config = {}) : config_(config) {}
  void recentre(const Vec2& centre) { centre_ = centre; }
  const Vec2& centre() const { return centre_; }
  bool insideCircle(const Vec2& p) const { return (p - centre_).norm() <= config_.safety_radius; }
  bool insideCorridor(const std::vector<Vec2>& path, const Vec2& p) const {
    return project(path, p).distance <= config_.corridor_half_width;
  }
  const SafetyZonesConfig& config() const { return config_; }

 private:
  SafetyZonesConfig config_;
  Vec2 centre_ = Vec2::Zero();
};

// Distance along the path, from `from` m on, to the first place where the robot grown by the
// corridor (v's half size) would touch a Full or Mixed cell, looking `horizon` m ahead;
// infinity when the corridor is clear.
double obstacleDistanceAlong(const Visibility& v, const std::vector<Vec2>& path, double from,
                             double horizon);

}  // namespace planner_quadtree
