#pragma once
// The driver's ROS adapter: one serial transport and one board handler per device,
// publishing the topics of docs/INTERFACES.md, serving the sonar services, forwarding
// cmd_vel to the motor board and reporting every device on /diagnostics. Used by the
// robot_driver/Driver nodelet and the robot_driver_node executable.

#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_msgs/SetSonarMode.h>
#include <fusion_msgs/TurretCommand.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/transform_broadcaster.h>

#include <array>
#include <memory>
#include <mutex>

#include "driver_params.h"
#include "robot_driver/boards/beacon_board.h"
#include "robot_driver/boards/compass_device.h"
#include "robot_driver/boards/encoder_board.h"
#include "robot_driver/boards/sonar_board.h"
#include "robot_driver/diagnostics/event_counter.h"
#include "robot_driver/transport/serial_transport.h"

namespace robot_driver {
namespace ros_adapter {

class Driver {
 public:
  // name: the node or nodelet name, which prefixes the diagnostic status names.
  Driver(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name);
  ~Driver();

 private:
  // What every device has: its transport, a lock serialising its handler, activity.
  struct Device {
    std::string name;
    bool present = true;  // <name>/enabled: false for a robot without this board
    double period = 1.0;  // s between readings (robot.yaml rates)
    std::mutex mutex;
    std::unique_ptr<transport::SerialTransport> transport;
    ros::Time last_output;
    uint64_t outputs = 0;
    uint64_t dropped_before_clock = 0;  // bytes received before ROS time started
    uint64_t reported_rejections = 0;   // for the WARN level: new rejections since last report
    diagnostics::EventCounter out_of_limits;  // sonar echoes outside the range limits
  };

  void setUpPublishers(ros::NodeHandle& nh);
  void setUpBoards();
  void startTransports();
  bool clockRunning(Device& device, std::size_t bytes);
  // The arrival time of compass bytes received at ROS time `now`.
  double compassArrival(double now) const;

  void onWheels(const boards::WheelState& w);
  void onOdometry(const boards::OdometryStep& o);
  void onHeading(const boards::CompassOutput& h);
  void onBelt(const boards::BeltEcho& e);
  void onTurret(const boards::TurretEcho& e);
  void onTurretPosition(const boards::TurretPosition& p);
  void onBeaconRange(const boards::BeaconRangeOutput& r);
  // Records a turret's angle and publishes it as the turret joint's state.
  void turretMoved(uint8_t turret, double angle, const ros::Time& stamp);
  void publishTurretJoints(const std::vector<double>& angles, const ros::Time& stamp);
  // REP-117 range of an echo; counts echoes outside the limits.
  float rangeValue(bool echo, double range, double min_range, double max_range, const char* sensor);
  void republishTurretJoints(const ros::TimerEvent&);

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void sendWheelSpeeds(const ros::TimerEvent&);
  void onSonarConnected();
  bool setSonarMode(fusion_msgs::SetSonarMode::Request& req,
                    fusion_msgs::SetSonarMode::Response& res);
  bool turretCommand(fusion_msgs::TurretCommand::Request& req,
                     fusion_msgs::TurretCommand::Response& res);
  // Sends a sonar command and waits for its acknowledgement; fills `message`.
  bool sendSonarCommand(const std::vector<uint8_t>& bytes, uint8_t type, uint8_t sequence,
                        std::string* message);

  void diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& s, const boards::LinkStats& link);
  // Adds `diagnose` for the device, or a "not configured" status when it is absent.
  void addDiagnostics(Device& device,
                      void (Driver::*diagnose)(diagnostic_updater::DiagnosticStatusWrapper&));
  void diagnoseEncoders(diagnostic_updater::DiagnosticStatusWrapper& s);
  void diagnoseCompass(diagnostic_updater::DiagnosticStatusWrapper& s);
  void diagnoseSonar(diagnostic_updater::DiagnosticStatusWrapper& s);
  void diagnoseBeacons(diagnostic_updater::DiagnosticStatusWrapper& s);

  DriverParams params_;
  transport::IoThread io_;
  Device encoders_, compass_, sonar_, beacons_;
  std::unique_ptr<boards::EncoderBoard> encoder_board_;
  std::unique_ptr<boards::CompassDevice> compass_device_;
  std::unique_ptr<boards::SonarBoard> sonar_board_;
  std::unique_ptr<boards::BeaconBoard> beacon_board_;

  ros::Publisher ticks_pub_, joint_states_pub_, increment_pub_, odom_pub_;
  ros::Publisher imu_pub_, heading_pub_;
  std::vector<ros::Publisher> belt_pubs_;
  std::vector<std::vector<ros::Publisher>> turret_pubs_;  // [turret][receiver]
  ros::Publisher beacon_pub_;
  std::vector<sensor_msgs::Range> belt_ranges_;  // templates: frame, fov, limits
  std::vector<std::vector<sensor_msgs::Range>> turret_ranges_;
  tf2_ros::TransformBroadcaster tf_;  // odom -> base_link only; the URDF has the rest

  std::mutex command_mutex_;  // cmd_vel state and the belt's current mode
  geometry_msgs::Twist last_cmd_vel_;
  ros::Time last_cmd_vel_time_;
  protocol::BeltPattern belt_pattern_;
  double belt_max_range_;
  std::mutex service_mutex_;  // one sonar command in flight at a time

  ros::Subscriber cmd_vel_sub_;
  std::vector<double> turret_angle_;  // latest known per turret, under sonar_.mutex
  ros::Timer command_timer_, diagnostics_timer_, turret_tf_timer_, clock_sync_timer_;
  void requestIdents(const ros::TimerEvent&);
  ros::ServiceServer set_mode_srv_, turret_srv_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace ros_adapter
}  // namespace robot_driver
