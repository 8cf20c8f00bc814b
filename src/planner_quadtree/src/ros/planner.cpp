#include "planner.h"

#include <nav_msgs/Path.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <sstream>

#include "diagnostics.h"
#include "map_conversion.h"
#include "planner_markers.h"
#include "planner_quadtree/Setpoint.h"
#include "planner_quadtree/core/navigation/safety_zones.h"

namespace planner_quadtree {
namespace ros_adapter {
namespace {

std::string describe(const Vec2& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

Planner::Planner(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      params_(readPlannerNodeParams(pnh)),
      tf_listener_(tf_buffer_),
      planner_(params_.core.planner),
      navigator_(params_.core.navigator, params_.core.zones) {
  if (params_.map_source == MapSource::Grid) {
    grid_sub_ = nh_.subscribe("map", 2, &Planner::onGrid, this);
    update_sub_ = nh_.subscribe("map_updates", 20, &Planner::onGridUpdate, this);
  } else {
    octomap_sub_ = nh_.subscribe("octomap", 2, &Planner::onOctomap, this);
  }
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 5, &Planner::onSimpleGoal, this);
  global_plan_pub_ = pnh_.advertise<nav_msgs::Path>("global_plan", 1, true);
  local_plan_pub_ = pnh_.advertise<nav_msgs::Path>("local_plan", 1);
  setpoint_pub_ = pnh_.advertise<planner_quadtree::Setpoint>("setpoint", 5);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 5);

  action_ = std::make_unique<ActionServer>(nh_, "move_base", false);
  action_->registerGoalCallback([this] { onActionGoal(); });
  action_->registerPreemptCallback([this] { onActionPreempt(); });
  action_->start();

  navigator_timer_ =
      nh_.createTimer(ros::Duration(params_.navigator_period), &Planner::onNavigatorTimer, this);
  if (params_.marker_period > 0.0) {
    marker_timer_ =
        nh_.createTimer(ros::Duration(params_.marker_period), &Planner::publishMarkers, this);
  }
  diag_timer_ =
      nh_.createTimer(ros::Duration(params_.diagnostic_period), &Planner::publishDiagnostics, this);
}

// ---- Map input --------------------------------------------------------------------------

void Planner::refuseMap(const std::string& why) {
  ++map_messages_refused_;
  last_map_error_ = why;
  ROS_WARN_THROTTLE(5.0, "%s", why.c_str());
}

void Planner::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  OccupancyGrid grid;
  const std::string why = fromMessage(*msg, &grid);
  if (!why.empty()) return refuseMap("map refused: " + why);
  useMap(std::move(grid));
}

void Planner::onGridUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
  if (!has_map_) return;  // offsets into a map not seen yet
  CellRect changed;
  const std::string why = applyUpdate(*msg, &received_, &changed);
  if (!why.empty()) return refuseMap("map update refused: " + why);
  last_map_time_ = ros::Time::now();
  refreshMap();
}

void Planner::onOctomap(const octomap_msgs::Octomap::ConstPtr& msg) {
  OccupancyGrid grid;
  const std::string why = fromOctomap(*msg, params_.octomap_min_z, params_.octomap_max_z, &grid);
  if (!why.empty()) return refuseMap("OctoMap refused: " + why);
  useMap(std::move(grid));
}

void Planner::useMap(OccupancyGrid grid) {
  last_map_time_ = ros::Time::now();
  const bool same = has_map_ && sameGeometry(received_, grid);
  received_ = std::move(grid);
  if (same) {
    refreshMap();  // the same map again with some cells changed: an incremental update
    return;
  }
  has_map_ = false;
  refreshMap();
  const std::string why = planner_.setMap(grid_);
  has_map_ = why.empty();
  if (!has_map_) return refuseMap("map refused by the planner: " + why);
  ROS_INFO("planner: map %d x %d cells at %.3f m", grid_.width, grid_.height, grid_.resolution);
  if (active_) {
    std::string pose_error;
    const auto pose = robotPose(&pose_error);
    if (pose) syncPath(planner_.planTo(pose->position(), goal_).status);
  }
}

void Planner::refreshMap() {
  OccupancyGrid next = received_;
  std::string why;
  if (const auto pose = robotPose(&why)) {
    const double r = params_.clear_radius, res = next.resolution;
    const RoadmapConfig& rc = params_.core.planner.global.roadmap;
    const Vec2 half = Vec2(rc.robot_size_x, rc.robot_size_y) / 2.0;
    const int cx = static_cast<int>(std::floor((pose->x - next.origin_x) / res));
    const int cy = static_cast<int>(std::floor((pose->y - next.origin_y) / res));
    const int n = static_cast<int>(std::ceil(std::max(r, half.norm()) / res));
    for (int y = cy - n; y <= cy + n; ++y) {
      for (int x = cx - n; x <= cx + n; ++x) {
        if (!next.contains(x, y)) continue;
        const Vec2 centre = next.toWorld(x + 0.5, y + 0.5);
        const Vec2 offset = (centre - pose->position()).cwiseAbs();
        float& v = next.at(x, y);
        // Under the robot's own footprint nothing else can be (a sonar arc may say so);
        // around it, what the sonar cannot see stays unknown.
        const double cell = res / 2.0;  // any cell the footprint overlaps
        const bool under_robot = offset.x() < half.x() + cell && offset.y() < half.y() + cell;
        const bool unknown_near =
            offset.norm() <= r &&
            classify(v, next.encoding, params_.core.planner.global.quadtree.thresholds) ==
                CellClass::Unknown;
        if (under_robot || unknown_near) v = 0.0f;  // free in both encodings
      }
    }
  }
  if (!has_map_) {
    grid_ = std::move(next);  // useMap() hands it to the planner
    return;
  }
  const CellRect changed = changedCells(grid_, next);
  grid_ = std::move(next);
  if (!changed.empty()) mapChanged(changed);
}

void Planner::mapChanged(const CellRect& changed) {
  std::string why;
  const auto pose = robotPose(&why);
  const Vec2 robot = pose ? pose->position() : (last_pose_ ? last_pose_->position() : goal_);
  const ReplanResult r = planner_.mapChanged(grid_, changed, robot);
  if (r.action == Replan::Local) ++local_replans_;
  if (r.action == Replan::Global) ++global_replans_;
  ROS_DEBUG("planner: map change [%d, %d) x [%d, %d): %s", changed.x0, changed.x1, changed.y0,
            changed.y1, toString(r.action));
  if (r.action == Replan::Local || r.action == Replan::Global) {
    ROS_INFO("planner: %s replan after a map change, path %zu points",
             r.action == Replan::Local ? "local" : "global", planner_.path().size());
  }
  if (r.action == Replan::Failed && active_) {
    ROS_WARN_THROTTLE(2.0, "planner: no path after a map change (%s)", toString(r.status));
  }
  syncPath(r.status);
}

void Planner::syncPath(PlanStatus status) {
  if (!planner_.path().empty()) {
    path_ = planner_.path();
    failing_since_ = ros::Time();
    return;
  }
  if (failing_since_.isZero()) failing_since_ = ros::Time::now();
  last_failure_ = status;
}

// ---- Goals ------------------------------------------------------------------------------

void Planner::onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  // A goal from rviz replaces an action goal, as in move_base.
  if (action_->isActive()) {
    action_->setPreempted(move_base_msgs::MoveBaseResult(),
                          "replaced by a goal on move_base_simple/goal");
  }
  const std::string why = startGoal(*msg);
  if (!why.empty()) ROS_WARN("planner: goal refused: %s", why.c_str());
  from_action_ = false;
}

void Planner::onActionGoal() {
  const auto goal = action_->acceptNewGoal();  // preempts the previous one
  from_action_ = true;
  const std::string why = startGoal(goal->target_pose);
  if (!why.empty()) {
    ROS_WARN("planner: MoveBase goal refused: %s", why.c_str());
    action_->setAborted(move_base_msgs::MoveBaseResult(), why);
  }
}

void Planner::onActionPreempt() {
  // A new goal also preempts; onActionGoal takes that one.
  if (action_->isNewGoalAvailable() || !action_->isActive()) return;
  action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
  finish(false, "cancelled");  // the action is no longer active: only stops
}

std::string Planner::startGoal(const geometry_msgs::PoseStamped& goal) {
  active_ = false;
  std::string why;
  const auto& p = goal.pose.position;
  const auto& q = goal.pose.orientation;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.x) ||
      !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
    why = "the goal has NaN or infinite coordinates";
  }
  geometry_msgs::PoseStamped in_map;
  if (why.empty()) {
    const std::string frame =
        goal.header.frame_id.empty() ? params_.map_frame : goal.header.frame_id;
    geometry_msgs::PoseStamped latest = goal;
    latest.header.frame_id = frame;
    latest.header.stamp = ros::Time(0);  // the latest transform: a goal is not a measurement
    try {
      in_map =
          tf_buffer_.transform(latest, params_.map_frame, ros::Duration(params_.transform_timeout));
    } catch (const tf2::TransformException& e) {
      why =
          "cannot transform the goal from " + frame + " to " + params_.map_frame + ": " + e.what();
    }
  }
  std::optional<Pose2> robot;
  if (why.empty()) {
    robot = robotPose(&why);
    if (!robot) why = "no robot pose: " + why;
  }
  if (why.empty()) {
    if (has_map_) refreshMap();  // the cells around where the robot is now
    const Vec2 g(in_map.pose.position.x, in_map.pose.position.y);
    const Plan plan = planner_.planTo(robot->position(), g);
    if (!plan.ok()) {
      why = std::string(toString(plan.status)) + " (goal " + describe(g) + ", robot " +
            describe(robot->position()) + ")";
    } else {
      active_ = true;
      goal_ = g;
      goal_yaw_ = tf2::getYaw(in_map.pose.orientation);
      blocked_since_ = ros::Time();
      failing_since_ = ros::Time();
      path_ = plan.path;
      navigator_.newLocalMap(robot->position());
      last_result_ = "driving to " + describe(g) + ", path " + std::to_string(plan.length) + " m";
      ROS_INFO("planner: %s", last_result_.c_str());
      publishPaths(*robot);
      return {};
    }
  }
  ++goals_refused_;
  last_result_ = "goal refused: " + why;
  return why;
}

void Planner::finish(bool succeeded, const std::string& text) {
  active_ = false;
  last_result_ = text;
  ROS_INFO("planner: %s", text.c_str());
  // Stand still at once rather than waiting for motor control's watchdog.
  std::string why;
  if (const auto pose = robotPose(&why)) publishSetpoint(*pose, 0.0, text);
  if (from_action_ && action_->isActive()) {
    if (succeeded) {
      action_->setSucceeded(move_base_msgs::MoveBaseResult(), text);
    } else {
      action_->setAborted(move_base_msgs::MoveBaseResult(), text);
    }
  }
}

// ---- Navigator --------------------------------------------------------------------------

std::optional<Pose2> Planner::robotPose(std::string* why) {
  try {
    const auto t = tf_buffer_.lookupTransform(params_.map_frame, params_.robot_frame, ros::Time(0),
                                              ros::Duration(params_.transform_timeout));
    return Pose2{t.transform.translation.x, t.transform.translation.y,
                 tf2::getYaw(t.transform.rotation)};
  } catch (const tf2::TransformException& e) {
    *why = e.what();
    return std::nullopt;
  }
}

void Planner::onNavigatorTimer(const ros::TimerEvent&) {
  if (!active_) return;
  const ros::Time now = ros::Time::now();
  const auto pose = robotPose(&last_pose_error_);
  if (!pose) return;  // no setpoint: motor control's watchdog stops the robot
  last_pose_error_.clear();
  if (last_pose_ && now > last_pose_time_) {
    const double v =
        (pose->position() - last_pose_->position()).norm() / (now - last_pose_time_).toSec();
    speed_ = 0.5 * speed_ + 0.5 * v;  // the estimate only sets the look-ahead distance
  }
  last_pose_ = pose;
  last_pose_time_ = now;

  const std::vector<Vec2>& path = path_;
  double obstacle = std::numeric_limits<double>::infinity();
  if (path.size() >= 2) {
    const RoadmapConfig& rc = params_.core.planner.global.roadmap;
    const Vec2 half =
        Vec2(rc.robot_size_x, rc.robot_size_y) / 2.0 + Vec2::Constant(params_.footprint_margin);
    const Visibility v(planner_.global().quadtree(), half, true);
    obstacle = obstacleDistanceAlong(v, path, project(path, pose->position()).along,
                                     params_.obstacle_horizon);
  }
  const NavigatorCommand cmd = navigator_.step(*pose, speed_, path, obstacle);
  mode_ = cmd.mode;
  if (cmd.leave_safety_circle) navigator_.newLocalMap(pose->position());

  if (cmd.mode == NavigationMode::GoalReached) {
    finish(true, "goal reached " + describe(goal_));
    return;
  }
  const bool blocked = cmd.mode == NavigationMode::Stopped || cmd.mode == NavigationMode::NoPath;
  if (blocked) {
    publishSetpoint(*pose, 0.0, toString(cmd.mode));
    if (blocked_since_.isZero()) blocked_since_ = now;
  } else {
    blocked_since_ = ros::Time();
    publishSetpoint(cmd.setpoint, cmd.speed_limit, toString(cmd.mode));
  }
  if ((blocked || !failing_since_.isZero()) &&
      (now - last_blocked_replan_).toSec() >= params_.blocked_replan_period) {
    // Blocked on the path, or the last replan failed: a global replan from here, around
    // what is now in the map.
    last_blocked_replan_ = now;
    const Plan plan = planner_.planTo(pose->position(), goal_);
    if (plan.ok()) ++global_replans_;
    syncPath(plan.status);
  }
  const ros::Time since = blocked ? blocked_since_ : failing_since_;
  if (!since.isZero() && (now - since).toSec() >= params_.blocked_timeout) {
    finish(false, std::string(blocked ? "stopped" : "no new path") + " for " +
                      std::to_string(params_.blocked_timeout) + " s: " +
                      (failing_since_.isZero() ? std::string(toString(cmd.mode))
                                               : std::string(toString(last_failure_))));
    return;
  }
  if (from_action_ && action_->isActive()) {
    move_base_msgs::MoveBaseFeedback feedback;
    feedback.base_position.header.stamp = now;
    feedback.base_position.header.frame_id = params_.map_frame;
    feedback.base_position.pose.position.x = pose->x;
    feedback.base_position.pose.position.y = pose->y;
    feedback.base_position.pose.orientation.z = std::sin(pose->theta / 2.0);
    feedback.base_position.pose.orientation.w = std::cos(pose->theta / 2.0);
    action_->publishFeedback(feedback);
  }
  publishPaths(*pose);
}

void Planner::publishSetpoint(const Pose2& pose, double speed_limit, const std::string& mode) {
  planner_quadtree::Setpoint sp;
  sp.header.stamp = ros::Time::now();
  sp.header.frame_id = params_.map_frame;
  sp.pose.x = pose.x;
  sp.pose.y = pose.y;
  sp.pose.theta = pose.theta;
  sp.speed_limit = speed_limit;
  sp.mode = mode;
  setpoint_pub_.publish(sp);
}

void Planner::publishPaths(const Pose2& robot) {
  const std::vector<Vec2>& path = path_;
  const ros::Time now = ros::Time::now();
  global_plan_pub_.publish(toPathMessage(path, params_.map_frame, now));
  // The local plan: the part of the path inside the local planner's window.
  const double half = params_.core.planner.local.window_size / 2.0;
  std::vector<Vec2> local;
  for (const Vec2& p : path) {
    if ((p - robot.position()).cwiseAbs().maxCoeff() > half) break;
    local.push_back(p);
  }
  local_plan_pub_.publish(toPathMessage(local, params_.map_frame, now));
}

void Planner::publishMarkers(const ros::TimerEvent&) {
  if (!has_map_ || marker_pub_.getNumSubscribers() == 0) return;
  const RoadmapConfig& rc = params_.core.planner.global.roadmap;
  const double half =
      std::max(rc.robot_size_x, rc.robot_size_y) / 2.0 + params_.core.zones.corridor_half_width;
  marker_pub_.publish(plannerMarkers(planner_.global().quadtree(), planner_.global().roadmap(),
                                     navigator_.zones(), path_, half, params_.map_frame,
                                     ros::Time::now()));
}

void Planner::publishDiagnostics(const ros::TimerEvent&) {
  diagnostic_msgs::DiagnosticStatus s;
  s.name = pnh_.getNamespace() + ": quadtree planner";
  if (!has_map_) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = last_map_error_.empty() ? "no map yet" : last_map_error_;
  } else if (active_ && !last_pose_error_.empty()) {
    s.level = diagnostic_msgs::DiagnosticStatus::WARN;
    s.message = "no robot pose: " + last_pose_error_;
  } else {
    s.level = diagnostic_msgs::DiagnosticStatus::OK;
    s.message = active_ ? std::string(toString(mode_)) : "idle";
  }
  const auto add = [&s](const std::string& k, const std::string& v) { addValue(s, k, v); };
  add("last result", last_result_);
  add("map", has_map_
                 ? std::to_string(grid_.width) + " x " + std::to_string(grid_.height) + " cells, " +
                       std::to_string(planner_.global().quadtree().leafCount()) + " leaves"
                 : "none");
  add("last map error", last_map_error_);
  add("map messages refused", std::to_string(map_messages_refused_));
  add("goals refused", std::to_string(goals_refused_));
  add("local replans", std::to_string(local_replans_));
  add("global replans", std::to_string(global_replans_));
  add("path points", std::to_string(path_.size()));
  add("replans failing", failing_since_.isZero() ? "no" : toString(last_failure_));
  publishStatus(diag_pub_, s);
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
