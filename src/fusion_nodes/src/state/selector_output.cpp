#include "fusion_nodes/state/selector_output.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fusion_nodes/planar_pose_conversions.h"

namespace fusion_nodes {

SelectorParams readSelectorParams(const ParamSource& pnh) {
  SelectorParams p;
  const auto positive = [&pnh](const std::string& key, double fallback) {
    const double v = pnh.param(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::runtime_error("parameter " + pnh.resolve(key) + " must be positive");
    }
    return v;
  };
  p.max_age = positive("max_age", p.max_age);
  p.rate = positive("rate", p.rate);
  const std::string rule = pnh.param("rule", "min_det");
  if (rule == "bhattacharyya") {
    p.rule = fusion_core::state::EstimateSelection::kBhattacharyya;
  } else if (rule != "min_det") {
    throw std::runtime_error("parameter " + pnh.resolve("rule") +
                             " must be min_det or bhattacharyya (got '" + rule + "')");
  }
  p.map_frame = pnh.param("frame_id", p.map_frame);
  p.odom_frame = pnh.param("odom_frame", p.odom_frame);
  p.base_frame = pnh.param("base_frame", p.base_frame);
  p.publish_map_tf = pnh.param("publish_map_tf", p.publish_map_tf);
  p.publish_odom_tf = pnh.param("publish_odom_tf", p.publish_odom_tf);
  return p;
}

SelectorOutput::SelectorOutput(const SelectorParams& params) : params_(params) { restart(); }

void SelectorOutput::restart() {
  last_published_ = 0.0;
  selector_ =
      std::make_unique<fusion_core::state::BestEstimateSelector>(params_.max_age, params_.rule);
}

SelectorOutput::Offer SelectorOutput::offer(const fusion_msgs::NodeEstimate::ConstPtr& msg) {
  if (msg->status == fusion_msgs::NodeEstimate::STATUS_FAILED) {
    ++failed_estimates_;
    return Offer::kFailed;
  }
  last_message_[msg->node] = msg;
  return selector_->offer(toPlanarEstimate(*msg)) ? Offer::kAccepted : Offer::kRejected;
}

std::optional<SelectorOutput::Output> SelectorOutput::next() {
  const auto best = selector_->best();
  // A new estimate, or another node's (possibly of the same instant).
  if (!best || (best->stamp <= last_published_ && best->node == selected_node_)) {
    return std::nullopt;
  }
  Output out;
  out.newer = best->stamp > last_published_;
  last_published_ = std::max(last_published_, best->stamp);
  selected_node_ = best->node;
  out.best = last_message_[best->node];
  out.mean = best->mean;
  out.pose.header.stamp.fromSec(best->stamp);
  out.pose.header.frame_id = params_.map_frame;
  out.pose.pose = toPoseWithCovariance(best->mean, best->covariance);
  out.odometry.header = out.pose.header;
  out.odometry.child_frame_id = params_.base_frame;
  out.odometry.pose = out.pose.pose;
  // The nodes estimate no velocity: the twist is unknown.
  for (int i = 0; i < 6; ++i) out.odometry.twist.covariance[i * 7] = 1e6;
  ++published_;
  return out;
}

}  // namespace fusion_nodes
