#pragma once
// The planner and navigator as a ROS shell around the core (thesis 5.3.3-5.3.4): the map in
// (grid + updates, or OctoMap), goals in (move_base_simple/goal, the MoveBase action), the
// global and local paths and the navigator's setpoints out (motor control turns them into
// cmd_vel), markers and /diagnostics. Single-threaded: every callback runs on one queue.

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <octomap_msgs/Octomap.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <string>

#include "planner_params.h"
#include "planner_quadtree/core/navigation/navigator.h"
#include "planner_quadtree/core/planners/path_planner.h"

namespace planner_quadtree {
namespace ros_adapter {

class Planner {
 public:
  Planner(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using ActionServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  // Map input.
  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onGridUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg);
  void onOctomap(const octomap_msgs::Octomap::ConstPtr& msg);
  void refuseMap(const std::string& why);  // counted, logged, on /diagnostics
  void useMap(OccupancyGrid grid);
  // The planning map: the received one with the unknown cells around the robot free (the
  // robot stands there; the sonar's dead zone leaves them unknown), to the planner.
  void refreshMap();
  void mapChanged(const CellRect& changed);
  // After a replan: the planner's path, or, when it has none (the replan failed), the last
  // one stays the navigator's, whose obstacle check stops the robot before anything on it.
  void syncPath(PlanStatus status);

  // Goals. Both sources end in startGoal(); a refused goal gets the reason.
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onActionGoal();
  void onActionPreempt();
  // Empty string when the goal is accepted and planned; else why not.
  std::string startGoal(const geometry_msgs::PoseStamped& goal);
  void finish(bool succeeded, const std::string& text);

  // Navigator.
  void onNavigatorTimer(const ros::TimerEvent&);
  std::optional<Pose2> robotPose(std::string* why);
  void publishSetpoint(const Pose2& pose, double speed_limit, const std::string& mode);
  void publishPaths(const Pose2& robot);
  void publishMarkers(const ros::TimerEvent&);
  void publishDiagnostics(const ros::TimerEvent&);

  ros::NodeHandle nh_, pnh_;
  PlannerNodeParams params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  PathPlanner planner_;
  Navigator navigator_;
  OccupancyGrid received_;  // the last map as received (plus its updates)
  OccupancyGrid grid_;      // what the planner has: received_ with the robot's cells cleared
  bool has_map_ = false;

  // The active goal (map frame) and where it came from.
  bool active_ = false;
  bool from_action_ = false;
  Vec2 goal_ = Vec2::Zero();
  double goal_yaw_ = 0.0;
  std::vector<Vec2> path_;  // what the navigator follows
  ros::Time blocked_since_, last_blocked_replan_;
  ros::Time failing_since_;  // replans failing since (zero: the path is current)
  PlanStatus last_failure_ = PlanStatus::Ok;
  std::optional<Pose2> last_pose_;
  ros::Time last_pose_time_;
  double speed_ = 0.0;
  NavigationMode mode_ = NavigationMode::NoPath;

  // Counters and last outcomes, for /diagnostics.
  std::string last_result_ = "no goal yet";
  std::string last_map_error_;
  std::string last_pose_error_;
  unsigned goals_refused_ = 0, map_messages_refused_ = 0, local_replans_ = 0, global_replans_ = 0;
  ros::Time last_map_time_;

  ros::Subscriber grid_sub_, update_sub_, octomap_sub_, simple_goal_sub_;
  ros::Publisher global_plan_pub_, local_plan_pub_, setpoint_pub_, marker_pub_, diag_pub_;
  std::unique_ptr<ActionServer> action_;
  ros::Timer navigator_timer_, marker_timer_, diag_timer_;
};

}  // namespace ros_adapter
}  // namespace planner_quadtree
