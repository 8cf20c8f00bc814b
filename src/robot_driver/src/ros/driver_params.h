#pragma once
// Reads the driver's parameters (config/driver.yaml, config/compass.yaml, documented there)
// into the core configurations. A bad value is an std::runtime_error naming the parameter.

#include <ros/node_handle.h>

#include <string>

#include "robot_driver/boards/beacon_board.h"
#include "robot_driver/boards/compass_device.h"
#include "robot_driver/boards/encoder_board.h"
#include "robot_driver/boards/sonar_board.h"
#include "robot_driver/config/beacon_map.h"
#include "robot_driver/config/robot_description.h"
#include "robot_driver/protocol/board_messages.h"
#include "robot_driver/transport/serial_transport.h"

namespace robot_driver {
namespace ros_adapter {

struct DriverParams {
  config::RobotDescription robot;
  config::BeaconMap beacons;
  std::string odom_frame = "odom";
  bool publish_odom_tf = true;
  double pose_unobserved_variance = 1e6;  // z, roll, pitch of odometry/wheel
  double roll_pitch_variance = 1e6;       // compass/imu: the compass measures yaw only

  transport::SerialSettings encoder_port, compass_port, sonar_port, beacon_port;
  boards::EncoderBoardConfig encoders;
  boards::CompassConfig compass;
  boards::SonarBoardConfig sonar;
  boards::BeaconBoardConfig beacons_board;

  double command_rate = 10.0;    // Hz, wheel speed setpoints to the motor board
  double cmd_vel_timeout = 0.5;  // s without cmd_vel before the wheels are stopped
  protocol::BeltPattern initial_pattern = protocol::BeltPattern::kCircular;
  double initial_max_range = 5.0;  // m
  double command_timeout = 1.0;    // s to wait for a board's acknowledgement
  double stale_periods = 5.0;      // data periods without data before a board is stale
  double clock_sync_period = 2.0;  // s between IDENT requests (clock synchronisation)
};

DriverParams readDriverParams(const ros::NodeHandle& pnh);

}  // namespace ros_adapter
}  // namespace robot_driver
