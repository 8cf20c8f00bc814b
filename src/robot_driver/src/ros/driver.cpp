#include "driver.h"

#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/CompassHeading.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <fusion_msgs/WheelTicks.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include <cmath>

#include "robot_driver/ros/transforms.h"
#include "robot_driver/sonar/range_limits.h"

namespace robot_driver {
namespace ros_adapter {

namespace {

sensor_msgs::Range rangeTemplate(const std::string& frame, double fov, double min_range,
                                 double max_range) {
  sensor_msgs::Range r;
  r.header.frame_id = frame;
  r.radiation_type = sensor_msgs::Range::ULTRASOUND;
  r.field_of_view = static_cast<float>(fov);
  r.min_range = static_cast<float>(min_range);
  r.max_range = static_cast<float>(max_range);
  return r;
}

const char* rangeClassName(sonar::RangeClass c) {
  return c == sonar::RangeClass::kTooClose ? "echo inside the dead zone (published as -Inf)"
                                           : "echo beyond max_range (published as +Inf)";
}

}  // namespace

Driver::Driver(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& name)
    : params_(readDriverParams(pnh)) {
  const config::RobotDescription& r = params_.robot;
  encoders_.name = "encoders";
  encoders_.present = params_.boards.encoders;
  compass_.present = params_.boards.compass;
  sonar_.present = params_.boards.sonar;
  beacons_.present = params_.boards.beacons;
  encoders_.period = 1.0 / r.encoders.read_rate;
  compass_.name = "compass";
  compass_.period = 1.0 / r.compass.rate;
  sonar_.name = "sonar";
  sonar_.period = 1.0 / (r.turrets.units.empty() ? r.sonar_belt.rate
                                                 : std::min(r.sonar_belt.rate, r.turrets.rate));
  beacons_.name = "beacons";
  beacons_.period = r.beacon_receivers.units.empty() ? 1.0 : 1.0 / r.beacon_receivers.rate;
  belt_pattern_ = params_.initial_pattern;
  belt_max_range_ = params_.initial_max_range;

  setUpPublishers(nh);
  setUpBoards();

  if (encoders_.present) {
    cmd_vel_sub_ = nh.subscribe("cmd_vel", 10, &Driver::onCmdVel, this);
    command_timer_ =
        nh.createTimer(ros::Duration(1.0 / params_.command_rate), &Driver::sendWheelSpeeds, this);
  }
  // robot_state_publisher turns the turret angles into tf; repeated while a turret stands
  // still, so a lookup at the time of a reading never extrapolates.
  if (sonar_.present && !r.turrets.units.empty()) {
    turret_tf_timer_ = nh.createTimer(ros::Duration(0.1), &Driver::republishTurretJoints, this);
  }
  clock_sync_timer_ =
      nh.createTimer(ros::Duration(params_.clock_sync_period), &Driver::requestIdents, this);
  set_mode_srv_ = nh.advertiseService("sonar/set_mode", &Driver::setSonarMode, this);
  turret_srv_ = nh.advertiseService("sonar/turret_command", &Driver::turretCommand, this);

  // The updater drops the first character of the name (the leading '/' of a node name).
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(
      nh, pnh, !name.empty() && name[0] == '/' ? name : "/" + name);
  diagnostics_->setHardwareID("robot_driver");
  addDiagnostics(encoders_, &Driver::diagnoseEncoders);
  addDiagnostics(compass_, &Driver::diagnoseCompass);
  addDiagnostics(sonar_, &Driver::diagnoseSonar);
  addDiagnostics(beacons_, &Driver::diagnoseBeacons);
  diagnostics_timer_ = nh.createTimer(ros::Duration(0.1),
                                      [this](const ros::TimerEvent&) { diagnostics_->update(); });

  startTransports();
}

Driver::~Driver() {
  command_timer_.stop();
  diagnostics_timer_.stop();
  turret_tf_timer_.stop();
  clock_sync_timer_.stop();
  // Transports first: their handlers use the boards.
  for (Device* d : {&encoders_, &compass_, &sonar_, &beacons_}) {
    if (d->transport) d->transport->stop();
  }
  io_.stop();
}

void Driver::setUpPublishers(ros::NodeHandle& nh) {
  // An absent board advertises nothing: no topic stands for a sensor the robot lacks.
  const config::RobotDescription& r = params_.robot;
  // Wheel and turret joints, for robot_state_publisher and the URDF (robot_urdf.py).
  if (encoders_.present || sonar_.present)
    joint_states_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 50);
  if (encoders_.present) {
    ticks_pub_ = nh.advertise<fusion_msgs::WheelTicks>("wheels/ticks", 50);
    increment_pub_ = nh.advertise<fusion_msgs::OdometryIncrement>("odometry/increment", 50);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odometry/wheel", 50);
  }
  if (compass_.present) {
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("compass/imu", 10);
    heading_pub_ = nh.advertise<fusion_msgs::CompassHeading>("compass/heading", 10);
  }
  if (beacons_.present) beacon_pub_ = nh.advertise<fusion_msgs::BeaconRange>("beacons/ranges", 20);
  if (!sonar_.present) return;
  for (std::size_t i = 0; i < r.sonar_belt.transducers.size(); ++i) {
    belt_pubs_.push_back(nh.advertise<sensor_msgs::Range>(r.beltTopic(i), 20));
    belt_ranges_.push_back(rangeTemplate(r.beltFrame(i), r.sonar_belt.field_of_view,
                                         r.sonar_belt.min_range, belt_max_range_));
  }
  turret_pubs_.resize(r.turrets.units.size());
  turret_ranges_.resize(r.turrets.units.size());
  turret_angle_.assign(r.turrets.units.size(), 0.0);
  for (std::size_t t = 0; t < r.turrets.units.size(); ++t) {
    const auto& turret = r.turrets.units[t];
    for (std::size_t k = 0; k < turret.receivers.size(); ++k) {
      turret_pubs_[t].push_back(nh.advertise<sensor_msgs::Range>(r.receiverTopic(t, k), 20));
      turret_ranges_[t].push_back(rangeTemplate(r.receiverFrame(t, k), r.turrets.field_of_view,
                                                r.turrets.min_range, r.turrets.max_range));
    }
  }
}

void Driver::setUpBoards() {
  if (encoders_.present) {
    encoder_board_ = std::make_unique<boards::EncoderBoard>(
        params_.encoders,
        boards::EncoderBoard::Outputs{[this](const boards::WheelState& w) { onWheels(w); },
                                      [this](const boards::OdometryStep& o) { onOdometry(o); }});
  }
  if (compass_.present) {
    compass_device_ = std::make_unique<boards::CompassDevice>(
        params_.compass, [this](const boards::CompassOutput& h) { onHeading(h); });
  }
  if (sonar_.present) {
    sonar_board_ = std::make_unique<boards::SonarBoard>(
        params_.sonar, boards::SonarBoard::Outputs{
                           [this](const boards::BeltEcho& e) { onBelt(e); },
                           [this](const boards::TurretEcho& e) { onTurret(e); },
                           [this](const boards::TurretPosition& e) { onTurretPosition(e); }});
  }
  if (beacons_.present) {
    beacon_board_ = std::make_unique<boards::BeaconBoard>(
        params_.beacons_board, [this](const boards::BeaconRangeOutput& r) { onBeaconRange(r); });
  }
}

bool Driver::clockRunning(Device& device, std::size_t bytes) {
  // Under simulated time, ROS time is 0 until the first /clock: nothing can be stamped.
  if (!ros::Time::now().isZero()) return true;
  device.dropped_before_clock += bytes;
  return false;
}

void Driver::startTransports() {
  const auto clock = [] { return ros::Time::now().toSec(); };
  const auto make = [&](Device& d, const transport::SerialSettings& s, auto&& feed) {
    if (!d.present) return;
    d.transport = std::make_unique<transport::SerialTransport>(
        io_.context(), s, clock, [this, &d, feed](const uint8_t* data, std::size_t n, double t) {
          std::lock_guard<std::mutex> lock(d.mutex);
          if (clockRunning(d, n)) feed(data, n, t);
        });
  };
  make(encoders_, params_.encoder_port,
       [this](const uint8_t* b, std::size_t n, double t) { encoder_board_->onBytes(b, n, t); });
  make(compass_, params_.compass_port, [this](const uint8_t* b, std::size_t n, double t) {
    compass_device_->onBytes(b, n, compassArrival(t));
  });
  make(sonar_, params_.sonar_port,
       [this](const uint8_t* b, std::size_t n, double t) { sonar_board_->onBytes(b, n, t); });
  make(beacons_, params_.beacon_port,
       [this](const uint8_t* b, std::size_t n, double t) { beacon_board_->onBytes(b, n, t); });

  if (encoders_.present) {
    encoders_.transport->setConnectedHandler([this] {
      std::lock_guard<std::mutex> lock(encoders_.mutex);
      // The board may have restarted while the link was down: follow its counters afresh.
      encoder_board_->resetCounters();
      encoders_.transport->write(encoder_board_->identRequest());
    });
  }
  if (sonar_.present) sonar_.transport->setConnectedHandler([this] { onSonarConnected(); });
  if (beacons_.present) {
    beacons_.transport->setConnectedHandler([this] {
      std::lock_guard<std::mutex> lock(beacons_.mutex);
      beacons_.transport->write(beacon_board_->identRequest());
    });
  }
  for (Device* d : {&encoders_, &compass_, &sonar_, &beacons_}) {
    if (d->transport) d->transport->start();
  }
}

double Driver::compassArrival(double now) const {
  // A board clock on ROS time shows how far ROS time has got even when this process has not
  // yet seen that /clock (a busy machine, a fast simulation): the compass, which has no
  // clock, is stamped with the later of the two. A board far ahead is another run's.
  if (!encoder_board_ || !params_.encoders.link.board_clock_is_host_time) return now;
  const double shown = encoder_board_->newestHostTime();
  return shown > now && shown < now + 1.0 ? shown : now;
}

void Driver::requestIdents(const ros::TimerEvent&) {
  if (encoders_.present) {
    std::lock_guard<std::mutex> lock(encoders_.mutex);
    encoders_.transport->write(encoder_board_->identRequest());
  }
  if (sonar_.present) {
    std::lock_guard<std::mutex> lock(sonar_.mutex);
    sonar_.transport->write(sonar_board_->identRequest());
  }
  if (beacons_.present) {
    std::lock_guard<std::mutex> lock(beacons_.mutex);
    beacons_.transport->write(beacon_board_->identRequest());
  }
}

void Driver::republishTurretJoints(const ros::TimerEvent&) {
  std::vector<double> angles;
  {
    std::lock_guard<std::mutex> lock(sonar_.mutex);
    angles = turret_angle_;
  }
  publishTurretJoints(angles, ros::Time::now());
}

void Driver::publishTurretJoints(const std::vector<double>& angles, const ros::Time& stamp) {
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  for (std::size_t t = 0; t < angles.size(); ++t)
    joints.name.push_back(params_.robot.turretJoint(t));
  joints.position = angles;
  joint_states_pub_.publish(joints);
}

// ---- board outputs (io thread, under the device's mutex) ----

void Driver::onWheels(const boards::WheelState& w) {
  ++encoders_.outputs;
  encoders_.last_output = ros::Time::now();
  const ros::Time stamp(w.stamp);
  fusion_msgs::WheelTicks ticks;
  ticks.header.stamp = stamp;
  ticks.header.frame_id = params_.robot.baseFrame();
  ticks.left = w.left;
  ticks.right = w.right;
  ticks.left_raw = w.left_raw;
  ticks.right_raw = w.right_raw;
  ticks.glitches = static_cast<uint32_t>(w.glitches);
  ticks_pub_.publish(ticks);

  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = {params_.robot.leftWheelJoint(), params_.robot.rightWheelJoint()};
  joints.position = {w.left_angle, w.right_angle};
  joints.velocity = {w.left_speed / params_.robot.wheels.radius,
                     w.right_speed / params_.robot.wheels.radius};
  joint_states_pub_.publish(joints);
}

void Driver::onOdometry(const boards::OdometryStep& o) {
  const ros::Time stamp(o.stamp);
  fusion_msgs::OdometryIncrement inc;
  inc.header.stamp = stamp;
  inc.header.frame_id = params_.robot.baseFrame();
  inc.start = ros::Time(o.start);
  inc.dx = o.increment.dx;
  inc.dy = o.increment.dy;
  inc.dtheta = o.increment.dtheta;
  inc.distance = o.increment.distance;
  std::copy(o.increment.covariance.begin(), o.increment.covariance.end(), inc.covariance.begin());
  increment_pub_.publish(inc);

  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = params_.odom_frame;
  odom.child_frame_id = params_.robot.baseFrame();
  odom.pose.pose.position.x = o.pose.x;
  odom.pose.pose.position.y = o.pose.y;
  odom.pose.pose.orientation = yawQuaternion(o.pose.yaw);
  planarCovariance(o.pose.covariance, params_.pose_unobserved_variance, odom.pose.covariance);
  odom.twist.twist.linear.x = o.linear;
  odom.twist.twist.angular.z = o.angular;
  odom.twist.covariance[0] = o.linear_variance;
  odom.twist.covariance[35] = o.angular_variance;
  for (int i : {7, 14, 21, 28}) odom.twist.covariance[i] = params_.pose_unobserved_variance;
  odom_pub_.publish(odom);

  if (params_.publish_odom_tf) {
    tf_.sendTransform(planarTransform(params_.odom_frame, params_.robot.baseFrame(), o.pose.x,
                                      o.pose.y, 0.0, o.pose.yaw, stamp));
  }
}

void Driver::onHeading(const boards::CompassOutput& h) {
  ++compass_.outputs;
  compass_.last_output = ros::Time::now();
  const ros::Time stamp(h.stamp);
  sensor_msgs::Imu imu;
  imu.header.stamp = stamp;
  imu.header.frame_id = params_.robot.compassFrame();
  imu.orientation = yawQuaternion(h.heading.yaw);
  imu.orientation_covariance = {params_.roll_pitch_variance, 0, 0, 0,
                                params_.roll_pitch_variance, 0, 0, 0,
                                h.heading.yaw_variance};
  imu.angular_velocity_covariance[0] = -1.0;  // REP-145: not measured
  imu.linear_acceleration_covariance[0] = -1.0;
  imu_pub_.publish(imu);

  fusion_msgs::CompassHeading msg;
  msg.header = imu.header;
  msg.sentence = nmea::headingKindName(h.heading.kind);
  msg.sensor_heading_deg = h.heading.sensor_deg;
  msg.magnetic_heading_deg = h.heading.magnetic_deg;
  msg.true_heading_deg = h.heading.true_deg;
  msg.yaw = h.heading.yaw;
  msg.yaw_variance = h.heading.yaw_variance;
  heading_pub_.publish(msg);
}

float Driver::rangeValue(bool echo, double range, double min_range, double max_range,
                         const char* sensor) {
  const auto c = sonar::classifyRange(echo, range, min_range, max_range);
  if (c == sonar::RangeClass::kTooClose || c == sonar::RangeClass::kTooFar) {
    sonar_.out_of_limits.add(std::string(sensor) + ": " + rangeClassName(c));
  }
  return sonar::rep117Range(c, range);
}

void Driver::turretMoved(uint8_t turret, double angle, const ros::Time& stamp) {
  turret_angle_.at(turret) = angle;
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp;
  joints.name = {params_.robot.turretJoint(turret)};
  joints.position = {angle};
  joint_states_pub_.publish(joints);
}

void Driver::onBelt(const boards::BeltEcho& e) {
  ++sonar_.outputs;
  sonar_.last_output = ros::Time::now();
  sensor_msgs::Range r = belt_ranges_[e.transducer];
  double max_range;
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    max_range = belt_max_range_;
  }
  r.max_range = static_cast<float>(max_range);
  r.header.stamp = ros::Time(e.stamp);
  r.range = rangeValue(e.echo, e.range, r.min_range, max_range, "belt");
  belt_pubs_[e.transducer].publish(r);
}

void Driver::onTurret(const boards::TurretEcho& e) {
  ++sonar_.outputs;
  sonar_.last_output = ros::Time::now();
  const ros::Time stamp(e.stamp);
  // The board checked the turret index and the receiver count against robot.yaml.
  for (std::size_t k = 0; k < e.echo.size(); ++k) {
    sensor_msgs::Range r = turret_ranges_[e.turret][k];
    r.header.stamp = stamp;
    r.range = rangeValue(e.echo[k], e.range[k], r.min_range, r.max_range, "turret");
    turret_pubs_[e.turret][k].publish(r);
  }
  turretMoved(e.turret, e.angle, stamp);
}

void Driver::onTurretPosition(const boards::TurretPosition& pos) {
  turretMoved(pos.turret, pos.angle, ros::Time(pos.stamp));
}

void Driver::onBeaconRange(const boards::BeaconRangeOutput& r) {
  ++beacons_.outputs;
  beacons_.last_output = ros::Time::now();
  fusion_msgs::BeaconRange msg;
  msg.header.stamp = ros::Time(r.stamp);
  msg.header.frame_id = params_.robot.beaconFrame(r.receiver);  // index checked by the board
  msg.receiver = r.receiver;
  msg.emitter = r.emitter;
  msg.range = r.range;
  const double sd = params_.robot.beacon_receivers.range_stddev;
  msg.variance = sd * sd;
  beacon_pub_.publish(msg);
}

}  // namespace ros_adapter
}  // namespace robot_driver
