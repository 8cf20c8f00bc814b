#pragma once
// Reads the driver's parameters (config/driver.yaml, config/compass.yaml, documented there)
// into the core configurations. A missing, bad or wrong-typed value is an
// std::runtime_error naming the parameter, never a silent default; an unknown key is a
// warning naming it (a misspelt key would otherwise leave its default in place unnoticed).

#include <XmlRpcValue.h>
#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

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

// Which boards the robot has (`<board>/enabled`): an absent board has no port, publishes
// nothing and is reported on /diagnostics as not configured.
struct BoardPresence {
  bool encoders = true, compass = true, sonar = true, beacons = true;
};

struct DriverParams {
  BoardPresence boards;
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

// The parameter tree of a namespace, as the parameter server returns it, as YAML (types
// kept: booleans, integers, doubles, strings, lists, maps).
YAML::Node toYaml(XmlRpc::XmlRpcValue value);

// Reads the parameters from the tree of the private namespace `ns` (which names the keys in
// errors: "/robot_driver/encoders/speed_margin"). `warnings` gets one line per unknown key.
DriverParams readDriverParams(const YAML::Node& tree, const std::string& ns,
                              std::vector<std::string>* warnings);

// Fetches ~ from the parameter server, reads it and logs the warnings.
DriverParams readDriverParams(const ros::NodeHandle& pnh);

}  // namespace ros_adapter
}  // namespace robot_driver
