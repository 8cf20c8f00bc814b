#include "planner_quadtree/core/navigation/tracking_controller.h"

#include <algorithm>
#include <cmath>

namespace planner_quadtree {

std::string validateTrackingGains(const TrackingGains& g) {
  if (!(g.k_tangential >= 0.0 && g.k_normal >= 0.0 && g.k_heading >= 0.0 &&
        std::isfinite(g.k_tangential + g.k_normal + g.k_heading))) {
    return "tracking gains must be non-negative numbers";
  }
  return {};
}

TrackingErrors trackingErrors(const Pose2& ref, const Pose2& robot) {
  const double dx = ref.x - robot.x, dy = ref.y - robot.y;
  const double c = std::cos(ref.theta), s = std::sin(ref.theta);
  return {wrapAngle(ref.theta - robot.theta), dx * c + dy * s, -dx * s + dy * c};
}

WheelSpeeds trackingControl(const TrackingGains& g, const DifferentialDriveConfig& drive,
                            const Reference& reference, const Pose2& robot) {
  const TrackingErrors e = trackingErrors(reference.pose, robot);
  double left = reference.speeds.left + g.k_tangential * e.along - g.k_normal * e.cross -
                g.k_heading * e.heading;
  double right = reference.speeds.right + g.k_tangential * e.along + g.k_normal * e.cross +
                 g.k_heading * e.heading;
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > drive.max_wheel_speed) {
    left *= drive.max_wheel_speed / peak;
    right *= drive.max_wheel_speed / peak;
  }
  return fromWheels(left, right, drive.track);
}

}  // namespace planner_quadtree
