// The driver's inputs: cmd_vel to wheel speed setpoints, and the sonar board's services.
#include <chrono>
#include <cmath>

#include "driver.h"

namespace robot_driver {
namespace ros_adapter {

namespace p = protocol;

void Driver::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(command_mutex_);
  last_cmd_vel_ = *msg;
  last_cmd_vel_time_ = ros::Time::now();
}

void Driver::sendWheelSpeeds(const ros::TimerEvent&) {
  double linear = 0.0, angular = 0.0;
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    const bool fresh = !last_cmd_vel_time_.isZero() &&
                       (ros::Time::now() - last_cmd_vel_time_).toSec() <= params_.cmd_vel_timeout;
    if (fresh) {
      linear = last_cmd_vel_.linear.x;
      angular = last_cmd_vel_.angular.z;
    }
  }
  const auto [left, right] =
      boards::EncoderBoard::wheelSpeeds(linear, angular, params_.robot.wheels.track);
  std::lock_guard<std::mutex> lock(encoders_.mutex);
  encoders_.transport->write(encoder_board_->wheelSpeedCommand(left, right));
}

void Driver::onSonarConnected() {
  std::lock_guard<std::mutex> lock(sonar_.mutex);
  sonar_.transport->write(sonar_board_->identRequest());
  p::BeltPattern pattern;
  double range;
  {
    std::lock_guard<std::mutex> command_lock(command_mutex_);
    pattern = belt_pattern_;
    range = belt_max_range_;
  }
  // Re-applies the current mode after a (re)connection; its acknowledgement is not awaited.
  uint8_t sequence = 0;
  sonar_.transport->write(sonar_board_->modeCommand(pattern, range, &sequence));
}

bool Driver::sendSonarCommand(const std::vector<uint8_t>& bytes, uint8_t type, uint8_t sequence,
                              std::string* message) {
  if (!sonar_.transport->stats().connected) {
    *message = "sonar board not connected (" + sonar_.transport->stats().last_error + ")";
    sonar_board_->acks().wait(type, sequence, std::chrono::milliseconds(0));  // forget it
    return false;
  }
  sonar_.transport->write(bytes);
  const auto status = sonar_board_->acks().wait(
      type, sequence,
      std::chrono::milliseconds(static_cast<int64_t>(params_.command_timeout * 1000)));
  if (!status) {
    *message = "no acknowledgement from the sonar board within " +
               std::to_string(params_.command_timeout) + " s";
    return false;
  }
  if (*status != p::AckStatus::kOk) {
    *message = std::string("sonar board refused the command: ") + p::ackStatusName(*status);
    return false;
  }
  *message = "ok";
  return true;
}

namespace {

constexpr const char* kNoSonar = "this robot has no sonar board (sonar/enabled is false)";

}  // namespace

bool Driver::setSonarMode(fusion_msgs::SetSonarMode::Request& req,
                          fusion_msgs::SetSonarMode::Response& res) {
  if (!sonar_.present) {
    res.success = false;
    res.message = kNoSonar;
    return true;
  }
  const auto& belt = params_.robot.sonar_belt;
  if (req.pattern > fusion_msgs::SetSonarMode::Request::PATTERN_ALTERNATING) {
    res.success = false;
    res.message = "pattern must be 0 (front only), 1 (circular) or 2 (alternating)";
    return true;
  }
  if (!(req.max_range >= belt.min_range && req.max_range <= belt.max_range)) {
    res.success = false;
    res.message = "max_range must lie within [" + std::to_string(belt.min_range) + ", " +
                  std::to_string(belt.max_range) + "] m";
    return true;
  }
  std::lock_guard<std::mutex> in_flight(service_mutex_);
  const auto pattern = static_cast<p::BeltPattern>(req.pattern);
  std::vector<uint8_t> bytes;
  uint8_t sequence = 0;
  {
    std::lock_guard<std::mutex> lock(sonar_.mutex);
    bytes = sonar_board_->modeCommand(pattern, req.max_range, &sequence);
  }
  res.success = sendSonarCommand(bytes, p::msg::kSetSonarMode, sequence, &res.message);
  if (res.success) {
    std::lock_guard<std::mutex> lock(command_mutex_);
    belt_pattern_ = pattern;
    belt_max_range_ = req.max_range;
  }
  return true;
}

bool Driver::turretCommand(fusion_msgs::TurretCommand::Request& req,
                           fusion_msgs::TurretCommand::Response& res) {
  if (!sonar_.present) {
    res.success = false;
    res.message = kNoSonar;
    return true;
  }
  const std::size_t turrets = params_.robot.turrets.units.size();
  if (req.turret >= turrets) {
    res.success = false;
    res.message = turrets == 0 ? "this robot has no turrets (robot.yaml)"
                               : "turret must be an index of robot.yaml turrets.units, 0 to " +
                                     std::to_string(turrets - 1);
    return true;
  }
  if (req.command > fusion_msgs::TurretCommand::Request::COMMAND_POINT_TO ||
      !std::isfinite(req.angle)) {
    res.success = false;
    res.message = "command must be 0 (reset) or 1 (point to a finite angle)";
    return true;
  }
  std::lock_guard<std::mutex> in_flight(service_mutex_);
  std::vector<uint8_t> bytes;
  uint8_t sequence = 0, type = 0;
  {
    std::lock_guard<std::mutex> lock(sonar_.mutex);
    if (req.command == fusion_msgs::TurretCommand::Request::COMMAND_RESET) {
      bytes = sonar_board_->turretResetCommand(req.turret, &sequence);
      type = p::msg::kTurretReset;
      res.angle = 0.0;
    } else {
      bytes = sonar_board_->turretPointCommand(req.turret, req.angle, &res.angle, &sequence);
      type = p::msg::kTurretPoint;
    }
  }
  res.success = sendSonarCommand(bytes, type, sequence, &res.message);
  return true;
}

}  // namespace ros_adapter
}  // namespace robot_driver
