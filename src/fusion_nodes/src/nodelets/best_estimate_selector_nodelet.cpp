// Thin ROS adapter of fusion_core::state::BestEstimateSelector (the thesis's "distri").
#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_core/state/best_estimate_selector.h>
#include <fusion_msgs/NodeEstimate.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

#include "fusion_nodes/planar_pose_conversions.h"

#include <map>
#include <memory>
#include <mutex>

namespace fusion_nodes {

class BestEstimateSelectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    double max_age = pnh.param("max_age", 1.0);
    if (!(max_age > 0.0)) {
      NODELET_ERROR("~max_age must be positive, got %f; using 1.0 s", max_age);
      max_age = 1.0;
    }
    frame_id_ = pnh.param<std::string>("frame_id", "map");
    selector_ = std::make_unique<fusion_core::state::BestEstimateSelector>(max_age);

    best_pub_ = nh.advertise<fusion_msgs::NodeEstimate>("best_estimate", 10);
    pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
    estimate_sub_ = nh.subscribe("estimates", 50, &BestEstimateSelectorNodelet::onEstimate, this);

    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    diagnostics_->setHardwareID("state_fusion");
    diagnostics_->add("best estimate selection", this, &BestEstimateSelectorNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(0.5),
                                        [this](const ros::TimerEvent&) { diagnostics_->update(); });
  }

  void onEstimate(const fusion_msgs::NodeEstimate::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_message_[msg->node] = msg;
    if (!selector_->offer(toPlanarEstimate(*msg))) {
      NODELET_WARN_THROTTLE(5.0,
                            "rejected an estimate from node '%s' (non-finite, not "
                            "positive definite, or older than its previous one)",
                            msg->node.c_str());
      return;
    }
    const auto best = selector_->best();
    if (!best) {
      return;
    }
    selected_node_ = best->node;
    best_pub_.publish(last_message_[best->node]);

    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = ros::Time(best->stamp);
    pose.header.frame_id = frame_id_;
    pose.pose = toPoseWithCovariance(best->mean, best->covariance);
    pose_pub_.publish(pose);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (selected_node_.empty()) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no estimate selected yet");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "selected " + selected_node_);
    }
    status.add("nodes", selector_->nodes());
    status.add("rejected estimates", selector_->rejected());
    status.add("selected node", selected_node_);
  }

  std::mutex mutex_;
  std::string frame_id_;
  std::unique_ptr<fusion_core::state::BestEstimateSelector> selector_;
  std::map<std::string, fusion_msgs::NodeEstimate::ConstPtr> last_message_;
  std::string selected_node_;
  ros::Publisher best_pub_;
  ros::Publisher pose_pub_;
  ros::Subscriber estimate_sub_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Timer diagnostics_timer_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::BestEstimateSelectorNodelet, nodelet::Nodelet)
