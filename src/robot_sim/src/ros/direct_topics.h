#pragma once
// Direct mode: the simulator stands in for the driver and publishes the driver's topics
// (docs/INTERFACES.md) from the device readings, with the driver's own ROS-free code for
// counter tracking, odometry and heading conversion, so both modes give the same data.
// It also offers the driver's sonar services and, like the driver, publishes joint_states
// for robot_state_publisher, which gives the sensor frames from the URDF (robot_urdf.py).
// In pty mode a record-only instance publishes the same topics under sim/measured/, stamped
// with each reading's measurement instant: the ground truth the driver's stamps are tested on.

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <vector>

#include "robot_driver/compass/deviation_table.h"
#include "robot_driver/config/robot_description.h"
#include "robot_driver/emulation/device_readings.h"
#include "robot_driver/encoders/differential_odometry.h"
#include "robot_driver/encoders/wheel_counter_tracker.h"
#include "robot_sim/sim/simulator.h"

namespace robot_sim {

struct DirectTopicsOptions {
  robot_driver::compass::DeviationTable deviation;  // what the "driver" corrects
  double variation_deg = 0.0;
  double yaw_stddev = 0.0175;  // rad, Table 6-1
  robot_driver::encoders::OdometryNoise odometry_noise;
  // A record of what was measured when (pty mode's sim/measured/...): the topics only, no
  // cmd_vel, services or transforms, which belong to the driver then.
  bool record_only = false;
  double pose_unobserved_variance = 1e6;  // z, roll, pitch of odometry/wheel, as the driver's
  double dynamo_speed_stddev = 0.01;      // m/s per wheel: the twist covariance, as driver.yaml's
};

class DirectTopics : public robot_driver::emulation::ReadingSink {
 public:
  DirectTopics(ros::NodeHandle& nh, const robot_driver::config::RobotDescription& robot,
               Simulator& simulator, const DirectTopicsOptions& options);

  void onWheels(const robot_driver::emulation::WheelReading& reading) override;
  void onCompass(const robot_driver::emulation::CompassReading& reading) override;
  void onSonar(const robot_driver::emulation::SonarReading& reading) override;
  void onTurret(const robot_driver::emulation::TurretReading& reading) override;
  void onBeacon(const robot_driver::emulation::BeaconReading& reading) override;

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) const;

 private:
  void onCmdVel(const geometry_msgs::Twist& twist);

  robot_driver::config::RobotDescription robot_;
  Simulator& simulator_;
  DirectTopicsOptions options_;
  robot_driver::encoders::WheelCounterTracker tracker_;
  robot_driver::encoders::Pose2D odometry_;
  double last_wheel_stamp_ = 0.0;
  uint64_t glitches_ = 0;

  ros::Publisher ticks_, joint_states_, increment_, odometry_pub_, imu_, heading_, beacons_;
  std::vector<ros::Publisher> belt_;
  std::vector<std::vector<ros::Publisher>> turret_receivers_;
  ros::Subscriber cmd_vel_;
  ros::ServiceServer set_mode_, turret_command_;
  tf2_ros::TransformBroadcaster tf_;  // odom -> base_link
};

}  // namespace robot_sim
