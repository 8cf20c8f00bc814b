#pragma once
// The best-estimate selector's ("distri", thesis 3.5.3) output without its ROS plumbing: its
// parameters (config/best_estimate_selector.yaml), the estimates it keeps and, at each tick of
// its rate, the selected estimate as pose and odometry messages. Driven by the
// BestEstimateSelector nodelet and by the offline bag tool.

#include <fusion_core/state/best_estimate_selector.h>
#include <fusion_msgs/NodeEstimate.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "fusion_nodes/state/param_source.h"

namespace fusion_nodes {

struct SelectorParams {
  double max_age = 1.0;  // s
  double rate = 20.0;    // Hz
  fusion_core::state::EstimateSelection rule =
      fusion_core::state::EstimateSelection::kMinDeterminant;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  bool publish_map_tf = true;
  bool publish_odom_tf = false;
};

// Throws std::runtime_error naming a bad parameter.
SelectorParams readSelectorParams(const ParamSource& pnh);

class SelectorOutput {
 public:
  enum class Offer { kAccepted, kFailed, kRejected };
  struct Output {
    fusion_msgs::NodeEstimate::ConstPtr best;  // the selected node's estimate message
    geometry_msgs::PoseWithCovarianceStamped pose;
    nav_msgs::Odometry odometry;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    bool newer = false;  // later than every previous output (tf may be sent)
  };

  explicit SelectorOutput(const SelectorParams& params);

  // kFailed: STATUS_FAILED (counted); kRejected: non-finite, not positive definite or older
  // than its node's previous one.
  Offer offer(const fusion_msgs::NodeEstimate::ConstPtr& msg);
  // One tick: the selected estimate when it is new or another node's.
  std::optional<Output> next();
  // After set pose: the nodes' new estimates may be older than the last output.
  void restart();

  const fusion_core::state::BestEstimateSelector& selector() const { return *selector_; }
  const std::string& selectedNode() const { return selected_node_; }
  std::uint64_t published() const { return published_; }
  std::uint64_t failed() const { return failed_estimates_; }

 private:
  SelectorParams params_;
  std::unique_ptr<fusion_core::state::BestEstimateSelector> selector_;
  std::map<std::string, fusion_msgs::NodeEstimate::ConstPtr> last_message_;
  std::string selected_node_;
  double last_published_ = 0.0;
  std::uint64_t published_ = 0, failed_estimates_ = 0;
};

}  // namespace fusion_nodes
