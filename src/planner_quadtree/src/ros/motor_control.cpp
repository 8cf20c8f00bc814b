#include "motor_control.h"

#include "diagnostics.h"

#include <geometry_msgs/Twist.h>
#include <tf2/utils.h>

#include <cmath>

namespace planner_quadtree {
namespace ros_adapter {

MotorControlNode::MotorControlNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      params_(readMotorControlNodeParams(pnh)),
      tf_listener_(tf_buffer_),
      control_(params_.core.motor) {
  setpoint_sub_ = nh_.subscribe("setpoint", 5, &MotorControlNode::onSetpoint, this);
  pose_sub_ = nh_.subscribe("pose", 5, &MotorControlNode::onPose, this);
  bumper_sub_ = nh_.subscribe(params_.bumper_topic, 5, &MotorControlNode::onBumper, this);
  reset_bumper_srv_ = pnh_.advertiseService("reset_bumper", &MotorControlNode::onResetBumper, this);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 5);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 5);
  timer_ =
      nh_.createTimer(ros::Duration(1.0 / params_.command_rate), &MotorControlNode::onTimer, this);
  diag_timer_ = nh_.createTimer(ros::Duration(params_.diagnostic_period),
                                &MotorControlNode::publishDiagnostics, this);
}

void MotorControlNode::onSetpoint(const planner_quadtree::Setpoint::ConstPtr& msg) {
  const auto& p = msg->pose;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) ||
      !std::isfinite(msg->speed_limit) || msg->speed_limit < 0.0 ||
      (!msg->header.frame_id.empty() && msg->header.frame_id != params_.map_frame)) {
    // Not taken: the watchdog stops the robot if only bad setpoints come.
    ++setpoints_refused_;
    ROS_WARN_THROTTLE(2.0, "motor control: setpoint refused (NaN, negative speed or frame %s)",
                      msg->header.frame_id.c_str());
    return;
  }
  control_.setSetpoint(ros::Time::now().toSec(), {p.x, p.y, p.theta}, msg->speed_limit);
  mode_ = msg->mode;
}

void MotorControlNode::onPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  const auto& c = msg->pose.covariance;
  var_x_ = c[0];
  var_y_ = c[7];
  var_yaw_ = c[35];
  covariance_time_ = msg->header.stamp;
}

void MotorControlNode::onBumper(const std_msgs::Bool::ConstPtr& msg) {
  if (msg->data) ROS_WARN_THROTTLE(1.0, "motor control: bumper pressed, emergency stop");
  control_.setBumper(msg->data);
}

bool MotorControlNode::onResetBumper(std_srvs::Trigger::Request&,
                                     std_srvs::Trigger::Response& res) {
  res.success = control_.resetBumper();
  res.message = res.success ? "bumper stop cleared" : "the bumper is still pressed";
  return true;
}

void MotorControlNode::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  try {
    const auto t = tf_buffer_.lookupTransform(params_.map_frame, params_.robot_frame, ros::Time(0));
    // The transform's own stamp: a pose source that stops publishing leaves it old (stale).
    if (t.header.stamp != last_tf_stamp_) {
      last_tf_stamp_ = t.header.stamp;
      // Covariance older than the pose timeout counts as unknown (too uncertain).
      const bool fresh =
          !covariance_time_.isZero() && std::abs((t.header.stamp - covariance_time_).toSec()) <=
                                            params_.core.motor.safety.pose_timeout;
      control_.setPose(
          t.header.stamp.toSec(),
          {t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)},
          fresh ? var_x_ : NAN, fresh ? var_y_ : NAN, fresh ? var_yaw_ : NAN);
    }
  } catch (const tf2::TransformException&) {
    // No pose: the monitor reports NoPose or PoseStale.
  }
  const MotorCommand cmd = control_.step(now.toSec());
  if (cmd.stop != StopReason::None && cmd.stop != stop_) {
    ++stops_;
    ROS_WARN("motor control: stop (%s)", toString(cmd.stop));
  }
  stop_ = cmd.stop;
  geometry_msgs::Twist twist;
  twist.linear.x = cmd.wheels.v;
  twist.angular.z = cmd.wheels.w;
  last_twist_ = twist;
  cmd_pub_.publish(twist);
}

void MotorControlNode::publishDiagnostics(const ros::TimerEvent&) {
  diagnostic_msgs::DiagnosticStatus s;
  s.name = pnh_.getNamespace() + ": motor control";
  // Idle (no setpoint yet) is normal; any other stop is worth a warning.
  s.level = stop_ == StopReason::None || stop_ == StopReason::NoSetpoint
                ? diagnostic_msgs::DiagnosticStatus::OK
                : diagnostic_msgs::DiagnosticStatus::WARN;
  s.message = stop_ == StopReason::None ? "driving" : std::string("stopped: ") + toString(stop_);
  const auto add = [&s](const std::string& k, const std::string& v) { addValue(s, k, v); };
  add("navigator mode", mode_);
  add("v (m/s)", std::to_string(last_twist_.linear.x));
  add("w (rad/s)", std::to_string(last_twist_.angular.z));
  add("stops", std::to_string(stops_));
  add("setpoints refused", std::to_string(setpoints_refused_));
  publishStatus(diag_pub_, s);
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
