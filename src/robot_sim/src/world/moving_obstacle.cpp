#include "robot_sim/world/moving_obstacle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace robot_sim {

MovingObstacle::MovingObstacle(MovingObstacleSpec spec) : spec_(std::move(spec)) {
  if (spec_.path.empty())
    throw std::invalid_argument("moving obstacle '" + spec_.name + "' has an empty path");
  if (!(spec_.speed >= 0.0))
    throw std::invalid_argument("moving obstacle '" + spec_.name + "' has a negative speed");
  const bool circle = spec_.shape == MovingObstacleSpec::Shape::kCircle;
  if (circle ? !(spec_.radius > 0.0) : !(spec_.length > 0.0 && spec_.width > 0.0))
    throw std::invalid_argument("moving obstacle '" + spec_.name + "' has a bad size");
  for (const auto& p : spec_.path)
    if (!p.allFinite())
      throw std::invalid_argument("moving obstacle '" + spec_.name + "' has a bad path point");
  if (spec_.mode == MovingObstacleSpec::Mode::kLoop && spec_.path.size() > 1)
    spec_.path.push_back(spec_.path.front());
  cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < spec_.path.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (spec_.path[i] - spec_.path[i - 1]).norm());
  total_ = cumulative_.back();
}

double MovingObstacle::arcLength(double t, double& direction) const {
  direction = 1.0;
  const double s = spec_.speed * std::max(0.0, t - spec_.start_time);
  if (total_ <= 0.0) return 0.0;
  switch (spec_.mode) {
    case MovingObstacleSpec::Mode::kLoop:
      return std::fmod(s, total_);
    case MovingObstacleSpec::Mode::kPingPong: {
      const double u = std::fmod(s, 2.0 * total_);
      if (u <= total_) return u;
      direction = -1.0;
      return 2.0 * total_ - u;
    }
    case MovingObstacleSpec::Mode::kOnce:
      return std::min(s, total_);
  }
  return 0.0;
}

Eigen::Vector2d MovingObstacle::pointAt(double s, Eigen::Vector2d& tangent) const {
  tangent = Eigen::Vector2d(1.0, 0.0);
  if (spec_.path.size() == 1) return spec_.path.front();
  std::size_t i = std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin();
  i = std::clamp<std::size_t>(i, 1, spec_.path.size() - 1);
  const Eigen::Vector2d a = spec_.path[i - 1], b = spec_.path[i];
  const double seg = cumulative_[i] - cumulative_[i - 1];
  if (seg > 0.0) tangent = (b - a) / seg;
  return seg > 0.0 ? Eigen::Vector2d(a + (s - cumulative_[i - 1]) * tangent) : a;
}

Pose2 MovingObstacle::poseAt(double t) const {
  double direction;
  const double s = arcLength(t, direction);
  Eigen::Vector2d tangent;
  const Eigen::Vector2d p = pointAt(s, tangent);
  tangent *= direction;
  return {p.x(), p.y(), std::atan2(tangent.y(), tangent.x())};
}

Eigen::Vector2d MovingObstacle::velocityAt(double t) const {
  if (t < spec_.start_time || total_ <= 0.0) return Eigen::Vector2d::Zero();
  if (spec_.mode == MovingObstacleSpec::Mode::kOnce &&
      spec_.speed * (t - spec_.start_time) >= total_)
    return Eigen::Vector2d::Zero();
  const Pose2 pose = poseAt(t);
  return spec_.speed * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw));
}

bool MovingObstacle::contains(const Pose2& pose, const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - pose.position();
  if (spec_.shape == MovingObstacleSpec::Shape::kCircle)
    return d.squaredNorm() <= spec_.radius * spec_.radius;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  return std::abs(u) <= spec_.length / 2 && std::abs(v) <= spec_.width / 2;
}

std::vector<Eigen::Vector2d> MovingObstacle::outline(const Pose2& pose) const {
  const bool circle = spec_.shape == MovingObstacleSpec::Shape::kCircle;
  const double hl = circle ? spec_.radius : spec_.length / 2;
  const double hw = circle ? spec_.radius : spec_.width / 2;
  const Pose2 frame{pose.x, pose.y, circle ? 0.0 : pose.yaw};
  return {frame.transform({hl, hw}), frame.transform({-hl, hw}), frame.transform({-hl, -hw}),
          frame.transform({hl, -hw})};
}

Eigen::Vector2d MovingObstacle::surfaceNormal(const Pose2& pose, const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - pose.position();
  if (spec_.shape == MovingObstacleSpec::Shape::kCircle)
    return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double u = (c * d.x() + s * d.y()) / (spec_.length / 2);
  const double v = (-s * d.x() + c * d.y()) / (spec_.width / 2);
  // Near a corner both faces are equally near: no single normal.
  if (std::abs(std::abs(u) - std::abs(v)) < 0.15) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d local = std::abs(u) > std::abs(v) ? Eigen::Vector2d(u > 0 ? 1 : -1, 0)
                                                          : Eigen::Vector2d(0, v > 0 ? 1 : -1);
  return {c * local.x() - s * local.y(), s * local.x() + c * local.y()};
}

}  // namespace robot_sim
