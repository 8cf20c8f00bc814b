// Thin ROS adapter of fusion_core::state::BestEstimateSelector (the thesis's "distri"): it keeps
// every state-fusion node's latest estimate and, at a fixed rate, publishes the selected one as
// the robot's pose (REP-105): best_estimate, pose, odometry, tf map -> odom (and, for a robot
// without wheel odometry in tf, odom -> base_link). Services: set_pose and reset, forwarded to
// every node on initialpose and reset.
#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_core/state/best_estimate_selector.h>
#include <fusion_msgs/NodeEstimate.h>
#include <fusion_msgs/SetPose.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <stdexcept>

#include "fusion_nodes/planar_pose_conversions.h"
#include "fusion_nodes/state/logical_sensor.h"
#include "fusion_nodes/state/reading_conversions.h"
#include "fusion_nodes/state/selector_output.h"
#include "fusion_nodes/state/state_filter.h"

namespace fusion_nodes {
namespace {

geometry_msgs::TransformStamped toTransform(const tf2::Transform& t, const ros::Time& stamp,
                                            const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform = tf2::toMsg(t);
  return m;
}

tf2::Transform planarTransform(const Eigen::Vector3d& pose) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, pose.z());
  return tf2::Transform(q, tf2::Vector3(pose.x(), pose.y(), 0.0));
}

}  // namespace

class BestEstimateSelectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      params_ = readSelectorParams(RosParamSource(pnh));
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
    output_ = std::make_unique<SelectorOutput>(params_);

    best_pub_ = nh.advertise<fusion_msgs::NodeEstimate>("best_estimate", 10);
    pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
    odometry_pub_ = nh.advertise<nav_msgs::Odometry>("odometry", 10);
    // Where rviz's "2D Pose Estimate" goes, and where every node listens.
    initial_pose_pub_ =
        nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(robotTopic(nh, "initialpose"), 5);
    reset_pub_ = nh.advertise<std_msgs::Empty>("reset", 5);
    estimate_sub_ = nh.subscribe("estimates", 50, &BestEstimateSelectorNodelet::onEstimate, this);
    set_pose_srv_ = pnh.advertiseService("set_pose", &BestEstimateSelectorNodelet::onSetPose, this);
    reset_srv_ = pnh.advertiseService("reset", &BestEstimateSelectorNodelet::onReset, this);
    if (params_.publish_map_tf && !params_.publish_odom_tf) {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    }
    publish_timer_ = nh.createTimer(ros::Duration(1.0 / params_.rate),
                                    &BestEstimateSelectorNodelet::onPublish, this);

    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    diagnostics_->setHardwareID("state_fusion");
    diagnostics_->add("best estimate selection", this, &BestEstimateSelectorNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(0.5),
                                        [this](const ros::TimerEvent&) { diagnostics_->update(); });
  }

  void onEstimate(const fusion_msgs::NodeEstimate::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (output_->offer(msg) == SelectorOutput::Offer::kRejected) {
      NODELET_WARN_THROTTLE(5.0,
                            "rejected an estimate from node '%s' (non-finite, not "
                            "positive definite, or older than its previous one)",
                            msg->node.c_str());
    }
  }

  void onPublish(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto out = output_->next();
    if (!out) return;
    best_pub_.publish(out->best);
    pose_pub_.publish(out->pose);
    odometry_pub_.publish(out->odometry);
    if (!out->newer) return;  // tf must not go back in time
    const ros::Time stamp = out->pose.header.stamp;
    const tf2::Transform map_base = planarTransform(out->mean);
    if (params_.publish_odom_tf) {
      tf_.sendTransform(toTransform(map_base, stamp, params_.odom_frame, params_.base_frame));
      if (params_.publish_map_tf) {
        tf_.sendTransform(toTransform(tf2::Transform::getIdentity(), stamp, params_.map_frame,
                                      params_.odom_frame));
      }
    } else if (params_.publish_map_tf) {
      publishMapToOdom(map_base, stamp);
    }
  }

  // map -> odom = (map -> base) * (odom -> base)^-1, with odom -> base at the estimate's time.
  void publishMapToOdom(const tf2::Transform& map_base, const ros::Time& stamp) {
    geometry_msgs::TransformStamped odom_base;
    try {
      odom_base = tf_buffer_->lookupTransform(params_.odom_frame, params_.base_frame, stamp);
    } catch (const tf2::TransformException&) {
      try {
        // Not yet (or no longer) buffered at that instant: the latest one.
        odom_base =
            tf_buffer_->lookupTransform(params_.odom_frame, params_.base_frame, ros::Time(0));
        ++tf_latest_used_;
      } catch (const tf2::TransformException& e) {
        ++tf_failures_;
        NODELET_WARN_THROTTLE(5.0, "no %s -> %s transform: %s", params_.odom_frame.c_str(),
                              params_.base_frame.c_str(), e.what());
        return;
      }
    }
    tf2::Transform t;
    tf2::fromMsg(odom_base.transform, t);
    tf_.sendTransform(
        toTransform(map_base * t.inverse(), stamp, params_.map_frame, params_.odom_frame));
  }

  bool onSetPose(fusion_msgs::SetPose::Request& req, fusion_msgs::SetPose::Response& res) {
    const auto m = planarFromPose(req.pose.pose);
    if (!req.pose.header.frame_id.empty() && req.pose.header.frame_id != params_.map_frame) {
      res.success = false;
      res.message = "the pose must be in frame " + params_.map_frame;
    } else if (!m || !covarianceHealthy(m->covariance)) {
      res.success = false;
      res.message = "the pose must be finite with a positive-definite x, y, yaw covariance";
    } else {
      geometry_msgs::PoseWithCovarianceStamped p = req.pose;
      p.header.frame_id = params_.map_frame;
      if (p.header.stamp.isZero()) p.header.stamp = ros::Time::now();
      initial_pose_pub_.publish(p);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        output_->restart();
      }
      res.success = true;
      res.message = "pose sent to every state-fusion node";
    }
    return true;
  }

  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    reset_pub_.publish(std_msgs::Empty());
    res.success = true;
    res.message = "reset sent to every state-fusion node";
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string& selected = output_->selectedNode();
    if (selected.empty()) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no estimate selected yet");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "selected " + selected);
    }
    status.add("nodes", output_->selector().nodes());
    status.add("rejected estimates", output_->selector().rejected());
    status.add("failed estimates (STATUS_FAILED)", output_->failed());
    status.add("selected node", selected);
    status.add("poses published", output_->published());
    status.add("map->odom with the latest odom transform", tf_latest_used_);
    status.add("map->odom not published (no odom transform)", tf_failures_);
  }

  std::mutex mutex_;
  SelectorParams params_;
  std::unique_ptr<SelectorOutput> output_;
  std::uint64_t tf_latest_used_ = 0, tf_failures_ = 0;
  ros::Publisher best_pub_, pose_pub_, odometry_pub_, initial_pose_pub_, reset_pub_;
  ros::Subscriber estimate_sub_;
  ros::ServiceServer set_pose_srv_, reset_srv_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Timer publish_timer_, diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::BestEstimateSelectorNodelet, nodelet::Nodelet)
