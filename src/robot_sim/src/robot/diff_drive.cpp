#include "robot_sim/robot/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace robot_sim {

Pose2 integrateArc(const Pose2& pose, double v, double w, double dt) {
  const double dtheta = w * dt;
  double dx, dy;
  if (std::abs(dtheta) < 1e-9) {
    dx = v * dt * std::cos(pose.yaw + dtheta / 2);
    dy = v * dt * std::sin(pose.yaw + dtheta / 2);
  } else {
    const double r = v / w;
    dx = r * (std::sin(pose.yaw + dtheta) - std::sin(pose.yaw));
    dy = -r * (std::cos(pose.yaw + dtheta) - std::cos(pose.yaw));
  }
  return {pose.x + dx, pose.y + dy, wrapAngle(pose.yaw + dtheta)};
}

void wheelSpeedsFor(double v, double w, double track, double max_speed, double& left,
                    double& right) {
  left = v - w * track / 2;
  right = v + w * track / 2;
  const double biggest = std::max(std::abs(left), std::abs(right));
  if (biggest > max_speed) {
    left *= max_speed / biggest;
    right *= max_speed / biggest;
  }
}

DiffDrive::DiffDrive(const RobotDescription& robot, const MotionParameters& parameters,
                     const Pose2& start, uint64_t seed)
    : robot_(robot),
      parameters_(parameters),
      true_track_(robot.wheels.track * parameters.track_scale),
      pose_(start),
      random_(seed, "motion"),
      speed_noise_{{parameters.speed_noise_stddev, parameters.speed_noise_correlation_time},
                   {parameters.speed_noise_stddev, parameters.speed_noise_correlation_time}},
      slip_{{parameters.slip_stddev, parameters.slip_correlation_time},
            {parameters.slip_stddev, parameters.slip_correlation_time}} {
  for (auto& s : slip_) s.start(random_);
}

void DiffDrive::command(double left, double right) {
  command_[0] = std::clamp(left, -robot_.wheels.max_speed, robot_.wheels.max_speed);
  command_[1] = std::clamp(right, -robot_.wheels.max_speed, robot_.wheels.max_speed);
}

void DiffDrive::tick(double dt, const World& world) {
  const double tau = parameters_.motor_time_constant;
  const double a = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
  const double scale[2] = {parameters_.radius_scale_left, parameters_.radius_scale_right};
  for (int i = 0; i < 2; ++i) {
    lagged_[i] = a * lagged_[i] + (1.0 - a) * command_[i];
    const double noise = speed_noise_[i].step(dt, random_);
    const double slip = std::clamp(parameters_.slip_mean + slip_[i].step(dt, random_), -0.5, 1.0);
    // A wheel at rest does not creep: noise scales with how fast the motor turns.
    const double turning = std::min(1.0, std::abs(lagged_[i]) / 0.05);
    rim_[i] = std::clamp(lagged_[i] + noise * turning, -robot_.wheels.max_speed * 1.1,
                         robot_.wheels.max_speed * 1.1);
    ground_[i] = rim_[i] * scale[i] * (1.0 - slip);
  }
  // Contact: a move that would put the footprint into an obstacle stops the robot while the
  // motors keep pushing and the wheels spin on the floor. A robot that something moved into
  // may still drive away.
  const Pose2 next = integrateArc(pose_, linearVelocity(), angularVelocity(), dt);
  const bool was_blocked = blocked_;
  blocked_ = world.collides(footprintCorners(robot_, next)) &&
             !world.collides(footprintCorners(robot_, pose_));
  if (blocked_) {
    for (int i = 0; i < 2; ++i) {
      rim_[i] *= parameters_.blocked_wheel_spin;
      ground_[i] = 0.0;
    }
    if (!was_blocked) ++collisions_;
  }
}

void DiffDrive::integrate(double dt) {
  if (dt <= 0.0) return;
  pose_ = integrateArc(pose_, linearVelocity(), angularVelocity(), dt);
  angle_[0] += rim_[0] / robot_.wheels.radius * dt;
  angle_[1] += rim_[1] / robot_.wheels.radius * dt;
}

}  // namespace robot_sim
