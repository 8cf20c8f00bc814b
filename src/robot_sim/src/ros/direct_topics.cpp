#include "direct_topics.h"

#include <fusion_msgs/BeaconRange.h>
#include <fusion_msgs/CompassHeading.h>
#include <fusion_msgs/OdometryIncrement.h>
#include <fusion_msgs/SetSonarMode.h>
#include <fusion_msgs/TurretCommand.h>
#include <fusion_msgs/WheelTicks.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>

#include "robot_driver/compass/heading_converter.h"
#include "robot_driver/sonar/range_limits.h"
#include "ros_helpers.h"

namespace robot_sim {

namespace emu = robot_driver::emulation;
using ros_helpers::stamp;

namespace {

robot_driver::encoders::CounterLimits limitsOf(const robot_driver::config::RobotDescription& r) {
  robot_driver::encoders::CounterLimits l;
  l.counts_per_metre = r.countsPerMetre();
  l.max_speed = r.wheels.max_speed;
  l.left_direction = r.encoders.left_direction;
  l.right_direction = r.encoders.right_direction;
  return l;
}

sensor_msgs::Range range(const std::string& frame, double fov, double min, double max, double t,
                         bool echo, double value) {
  sensor_msgs::Range m;
  m.header.stamp = stamp(t);
  m.header.frame_id = frame;
  m.radiation_type = sensor_msgs::Range::ULTRASOUND;
  m.field_of_view = static_cast<float>(fov);
  m.min_range = static_cast<float>(min);
  m.max_range = static_cast<float>(max);
  // REP-117 as the driver publishes it: +Inf for no echo within the range, -Inf for an echo
  // inside the dead zone (the boards report those at range 0).
  namespace sonar = robot_driver::sonar;
  m.range = sonar::rep117Range(sonar::classifyRange(echo, value, min, max), value);
  return m;
}

}  // namespace

DirectTopics::DirectTopics(ros::NodeHandle& nh, const robot_driver::config::RobotDescription& robot,
                           Simulator& simulator, const DirectTopicsOptions& options)
    : robot_(robot), simulator_(simulator), options_(options), tracker_(limitsOf(robot)) {
  ticks_ = nh.advertise<fusion_msgs::WheelTicks>("wheels/ticks", 50);
  joint_states_ = nh.advertise<sensor_msgs::JointState>("joint_states", 50);
  increment_ = nh.advertise<fusion_msgs::OdometryIncrement>("odometry/increment", 50);
  odometry_pub_ = nh.advertise<nav_msgs::Odometry>("odometry/wheel", 50);
  imu_ = nh.advertise<sensor_msgs::Imu>("compass/imu", 10);
  heading_ = nh.advertise<fusion_msgs::CompassHeading>("compass/heading", 10);
  for (const auto& topic : robot_.beltTopics())
    belt_.push_back(nh.advertise<sensor_msgs::Range>(topic, 20));
  for (std::size_t t = 0; t < robot_.turrets.units.size(); ++t) {
    std::vector<ros::Publisher> rx;
    for (std::size_t r = 0; r < robot_.turrets.units[t].receivers.size(); ++r)
      rx.push_back(nh.advertise<sensor_msgs::Range>(robot_.receiverTopic(t, r), 20));
    turret_receivers_.push_back(rx);
  }
  beacons_ = nh.advertise<fusion_msgs::BeaconRange>("beacons/ranges", 20);
  if (options_.record_only) return;
  cmd_vel_ = nh.subscribe("cmd_vel", 10, &DirectTopics::onCmdVel, this);
  set_mode_ =
      nh.advertiseService<fusion_msgs::SetSonarMode::Request, fusion_msgs::SetSonarMode::Response>(
          "sonar/set_mode", [this](auto& req, auto& res) {
            if (req.pattern > fusion_msgs::SetSonarMode::Request::PATTERN_ALTERNATING ||
                !std::isfinite(req.max_range) || req.max_range <= robot_.sonar_belt.min_range) {
              res.success = false;
              res.message = "pattern must be 0-2 and max_range above the dead zone";
              return true;
            }
            simulator_.onSonarMode(static_cast<emu::SonarPattern>(req.pattern), req.max_range);
            res.success = true;
            res.message = "applies from the next belt cycle";
            return true;
          });
  turret_command_ = nh.advertiseService<fusion_msgs::TurretCommand::Request,
                                        fusion_msgs::TurretCommand::Response>(
      "sonar/turret_command", [this](auto& req, auto& res) {
        if (req.turret >= robot_.turrets.units.size() ||
            req.command > fusion_msgs::TurretCommand::Request::COMMAND_POINT_TO ||
            !std::isfinite(req.angle)) {
          res.success = false;
          res.message = "unknown turret or command, or a non-finite angle";
          return true;
        }
        if (req.command == fusion_msgs::TurretCommand::Request::COMMAND_RESET) {
          simulator_.onTurretReset(req.turret);
          res.angle = 0.0;
        } else {
          simulator_.onTurretPointTo(req.turret, req.angle);
          const double step = robot_.turrets.step_deg * M_PI / 180.0;
          res.angle = wrapAngle(std::round(wrapAngle(req.angle) / step) * step);
        }
        res.success = true;
        return true;
      });
}

void DirectTopics::onCmdVel(const geometry_msgs::Twist& twist) {
  // The simulator counts what it rejects (not finite) or ignores (the route drives).
  simulator_.commandVelocity(twist.linear.x, twist.angular.z);
}

void DirectTopics::onWheels(const emu::WheelReading& r) {
  using Status = robot_driver::encoders::WheelCounterTracker::Status;
  const auto u = tracker_.update(r.left_count, r.right_count, r.stamp, r.left_speed, r.right_speed);
  if (u.status == Status::kGlitch || u.status == Status::kBadStamp) {
    ++glitches_;
    return;
  }
  const ros::Time now = stamp(r.stamp);
  const double counts_per_rad =
      robot_.encoders.counts_per_revolution * robot_.encoders.gear_ratio / (2 * M_PI);

  fusion_msgs::WheelTicks ticks;
  ticks.header.stamp = now;
  ticks.header.frame_id = robot_.baseFrame();
  ticks.left = tracker_.left();
  ticks.right = tracker_.right();
  ticks.left_raw = r.left_count;
  ticks.right_raw = r.right_count;
  ticks.glitches = static_cast<uint32_t>(tracker_.glitches());
  ticks_.publish(ticks);

  sensor_msgs::JointState joints;
  joints.header.stamp = now;
  joints.name = {robot_.leftWheelJoint(), robot_.rightWheelJoint()};
  joints.position = {tracker_.left() / counts_per_rad, tracker_.right() / counts_per_rad};
  joints.velocity = {r.left_speed / robot_.wheels.radius, r.right_speed / robot_.wheels.radius};
  joint_states_.publish(joints);

  if (u.status == Status::kOk) {
    const double cpm = robot_.countsPerMetre();
    const auto inc = robot_driver::encoders::odometryIncrement(
        u.left_delta / cpm, u.right_delta / cpm, robot_.wheels.track, options_.odometry_noise);
    fusion_msgs::OdometryIncrement m;
    m.header.stamp = now;
    m.header.frame_id = robot_.baseFrame();
    m.start = stamp(last_wheel_stamp_);
    m.dx = inc.dx;
    m.dy = inc.dy;
    m.dtheta = inc.dtheta;
    m.distance = inc.distance;
    std::copy(inc.covariance.begin(), inc.covariance.end(), m.covariance.begin());
    increment_.publish(m);
    robot_driver::encoders::integrate(odometry_, inc);
  }
  last_wheel_stamp_ = r.stamp;

  nav_msgs::Odometry odom;
  odom.header.stamp = now;
  odom.header.frame_id = "odom";
  odom.child_frame_id = robot_.baseFrame();
  odom.pose.pose.position.x = odometry_.x;
  odom.pose.pose.position.y = odometry_.y;
  odom.pose.pose.orientation = ros_helpers::yawQuaternion(odometry_.yaw);
  ros_helpers::planarCovariance(odometry_.covariance, options_.pose_unobserved_variance,
                                odom.pose.covariance);
  odom.twist.twist.linear.x = (r.left_speed + r.right_speed) / 2;
  odom.twist.twist.angular.z = (r.right_speed - r.left_speed) / robot_.wheels.track;
  // As the driver (robot_driver's EncoderBoard): the dynamos' noise through the wheel mean and
  // difference, and the unobserved axes at the unobserved variance.
  const double speed_variance = options_.dynamo_speed_stddev * options_.dynamo_speed_stddev;
  odom.twist.covariance[0] = 0.5 * speed_variance;
  odom.twist.covariance[35] = 2.0 * speed_variance / (robot_.wheels.track * robot_.wheels.track);
  for (int i : {7, 14, 21, 28}) odom.twist.covariance[i] = options_.pose_unobserved_variance;
  odometry_pub_.publish(odom);
  if (options_.record_only) return;
  tf_.sendTransform(ros_helpers::planarTransform("odom", robot_.baseFrame(), odometry_.x,
                                                 odometry_.y, 0.0, odometry_.yaw, now));
}

void DirectTopics::onCompass(const emu::CompassReading& r) {
  namespace compass = robot_driver::compass;
  const double magnetic = options_.deviation.magneticFromSensor(r.magnetic_heading_deg);
  const double true_heading = compass::wrap360(magnetic + options_.variation_deg);
  const double yaw = compass::enuYawFromHeading(true_heading);
  const double variance = options_.yaw_stddev * options_.yaw_stddev;

  fusion_msgs::CompassHeading h;
  h.header.stamp = stamp(r.stamp);
  h.header.frame_id = robot_.compassFrame();
  h.sentence = "HDG";
  h.sensor_heading_deg = r.magnetic_heading_deg;
  h.magnetic_heading_deg = magnetic;
  h.true_heading_deg = true_heading;
  h.yaw = yaw;
  h.yaw_variance = variance;
  heading_.publish(h);

  sensor_msgs::Imu imu;
  imu.header = h.header;
  imu.orientation = ros_helpers::yawQuaternion(yaw);
  imu.orientation_covariance = {1e6, 0, 0, 0, 1e6, 0, 0, 0, variance};  // yaw only
  imu.angular_velocity_covariance[0] = -1;                              // REP-145: not measured
  imu.linear_acceleration_covariance[0] = -1;
  imu_.publish(imu);
}

void DirectTopics::onSonar(const emu::SonarReading& r) {
  if (r.transducer >= belt_.size()) return;
  belt_[r.transducer].publish(range(robot_.beltFrame(r.transducer), robot_.sonar_belt.field_of_view,
                                    robot_.sonar_belt.min_range, simulator_.belt().maxRange(),
                                    r.stamp, r.echo, r.range));
}

void DirectTopics::onTurret(const emu::TurretReading& r) {
  if (r.turret >= turret_receivers_.size()) return;
  for (std::size_t i = 0; i < r.echo.size() && i < turret_receivers_[r.turret].size(); ++i)
    turret_receivers_[r.turret][i].publish(
        range(robot_.receiverFrame(r.turret, i), robot_.turrets.field_of_view,
              robot_.turrets.min_range, robot_.turrets.max_range, r.stamp, r.echo[i], r.ranges[i]));
  sensor_msgs::JointState joints;
  joints.header.stamp = stamp(r.stamp);
  joints.name = {robot_.turretJoint(r.turret)};
  joints.position = {r.angle};
  joint_states_.publish(joints);  // robot_state_publisher turns it into the turret's frame
}

void DirectTopics::onBeacon(const emu::BeaconReading& r) {
  if (!r.valid || r.receiver >= robot_.beacon_receivers.units.size()) return;  // no signal
  fusion_msgs::BeaconRange m;
  m.header.stamp = stamp(r.stamp);
  m.header.frame_id = robot_.beaconFrame(r.receiver);
  m.receiver = r.receiver;
  m.emitter = r.emitter;
  m.range = r.range;
  m.variance = robot_.beacon_receivers.range_stddev * robot_.beacon_receivers.range_stddev;
  beacons_.publish(m);
}

void DirectTopics::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) const {
  status.add("rejected wheel samples", glitches_);
}

}  // namespace robot_sim
