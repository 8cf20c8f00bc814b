#pragma once
// The differential-drive base: two speed-controlled wheels (150 W motors with dynamos and
// speed stabilisation, App. C). Each wheel's rotation follows its command with a first-order
// lag and some speed noise; the ground moves under it less than the rotation says, by the
// wheel's slip and effective-radius error, and the true distance between the wheels' contact
// points differs from robot.yaml's track. The encoders and dynamos measure the rotation, the
// ground truth is the motion, so dead reckoning with robot.yaml's geometry drifts
// systematically, as on the real robot. Against an obstacle the wheels spin on the floor:
// the encoders count while the robot does not move.

#include <cstdint>

#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"
#include "robot_sim/robot/robot_layout.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct MotionParameters {
  double motor_time_constant = 0.15;          // s
  double speed_noise_stddev = 0.005;          // m/s at the rim, Gauss-Markov
  double speed_noise_correlation_time = 0.5;  // s
  double slip_mean = 0.0;                     // fraction of the rim speed lost on the ground
  double slip_stddev = 0.01;
  double slip_correlation_time = 2.0;  // s
  // Systematic odometry error (config/sim.yaml; 1.0 for none): true / robot.yaml.
  double radius_scale_left = 0.995;  // effective wheel radius
  double radius_scale_right = 1.007;
  double track_scale = 1.015;  // distance between the wheels' contact points
  // While the robot pushes against an obstacle its wheels turn at this fraction of the speed
  // the motors drive them at (0: they stall, 1: they spin freely on the floor).
  double blocked_wheel_spin = 0.5;
};

class DiffDrive {
 public:
  DiffDrive(const RobotDescription& robot, const MotionParameters& parameters, const Pose2& start,
            uint64_t seed);

  // Wheel rim speed set-points (m/s), clamped to the robot's maximum wheel speed.
  void command(double left, double right);
  // One physics step: motor response, noise, slip, and the contact test for the next dt.
  void tick(double dt, const World& world);
  // Moves for dt at the current speeds (an exact arc).
  void integrate(double dt);

  const Pose2& pose() const { return pose_; }
  // Rim speeds of the wheels' rotation (m/s), what the dynamos measure.
  double leftRimSpeed() const { return rim_[0]; }
  double rightRimSpeed() const { return rim_[1]; }
  // Total wheel rotation (rad), what the encoders count.
  double leftAngle() const { return angle_[0]; }
  double rightAngle() const { return angle_[1]; }
  // Body velocity over the ground: forward (m/s) and yaw rate (rad/s).
  double linearVelocity() const { return (ground_[0] + ground_[1]) / 2; }
  double angularVelocity() const { return (ground_[1] - ground_[0]) / true_track_; }
  double commandedLeft() const { return command_[0]; }
  double commandedRight() const { return command_[1]; }
  bool blocked() const { return blocked_; }
  uint64_t collisions() const { return collisions_; }

 private:
  RobotDescription robot_;
  MotionParameters parameters_;
  double true_track_;
  Pose2 pose_;
  RandomStream random_;
  GaussMarkov speed_noise_[2];
  GaussMarkov slip_[2];
  double command_[2] = {0.0, 0.0};
  double lagged_[2] = {0.0, 0.0};  // motor response before noise
  double rim_[2] = {0.0, 0.0};
  double ground_[2] = {0.0, 0.0};
  double angle_[2] = {0.0, 0.0};
  bool blocked_ = false;
  uint64_t collisions_ = 0;
};

// Pose after moving at forward speed v and yaw rate w for dt.
Pose2 integrateArc(const Pose2& pose, double v, double w, double dt);

// Wheel rim speeds for a body velocity, scaled down together so that neither exceeds
// max_speed (the turn's curvature is kept).
void wheelSpeedsFor(double v, double w, double track, double max_speed, double& left,
                    double& right);

}  // namespace robot_sim
