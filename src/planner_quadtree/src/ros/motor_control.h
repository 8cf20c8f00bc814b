#pragma once
// Motor control as a ROS shell around the core's MotorControl (thesis 5.3.2): the navigator's
// setpoints in, geometry_msgs/Twist on cmd_vel out (the driver turns it into wheel speeds),
// at command_rate. It stops the robot (zero twist) when the setpoints stop (watchdog), the
// pose (tf map -> base_link) is stale, the fused pose's covariance is too large, or the
// bumper topic says pressed (latched until released and ~reset_bumper is called).

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <string>

#include "planner_params.h"
#include "planner_quadtree/Setpoint.h"
#include "planner_quadtree/core/navigation/motor_control.h"

namespace planner_quadtree {
namespace ros_adapter {

class MotorControlNode {
 public:
  MotorControlNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onSetpoint(const planner_quadtree::Setpoint::ConstPtr& msg);
  void onPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void onBumper(const std_msgs::Bool::ConstPtr& msg);
  bool onResetBumper(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void onTimer(const ros::TimerEvent&);
  void publishDiagnostics(const ros::TimerEvent&);

  ros::NodeHandle nh_, pnh_;
  MotorControlNodeParams params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  MotorControl control_;

  // The fused pose's variances (x, y, yaw) and when they came.
  double var_x_ = NAN, var_y_ = NAN, var_yaw_ = NAN;
  ros::Time covariance_time_;
  ros::Time last_tf_stamp_;
  StopReason stop_ = StopReason::NoSetpoint;
  std::string mode_;
  unsigned setpoints_refused_ = 0, stops_ = 0;
  geometry_msgs::Twist last_twist_;

  ros::Subscriber setpoint_sub_, pose_sub_, bumper_sub_;
  ros::Publisher cmd_pub_, diag_pub_;
  ros::ServiceServer reset_bumper_srv_;
  ros::Timer timer_, diag_timer_;
};

}  // namespace ros_adapter
}  // namespace planner_quadtree
