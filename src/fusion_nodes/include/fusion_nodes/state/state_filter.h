#pragma once
// One state-fusion node's filter as the ROS adapters use it: the fusion_core::state node that
// fusion_core's node factory builds from a NodeSpec, behind an interface that speaks
// fusion_msgs::InformationContribution. It checks every received contribution's layout and
// shape before the core sees it; the core keeps the per-peer accounting by sender name.

#include <fusion_core/state/fusion_node.h>
#include <fusion_core/state/node_factory.h>
#include <fusion_msgs/InformationContribution.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace fusion_nodes {

enum class ReceiveOutcome {
  kQueued,
  kOwn,          // our own contribution coming back over the topic
  kWrongLayout,  // another layout name or state dimension
  kMalformed,    // inconsistent sizes, non-finite values, no sender
  kFuture,       // stamped later than the receiver's clock by more than future_tolerance
  kOverflow,     // the core's queue was full
};

// A peer's accounting: the core's counters plus what was refused before the core.
struct PeerAccount {
  std::string sender;
  fusion_core::state::PeerCounters counters;
  std::uint32_t wrong_layout = 0;
  std::uint32_t malformed = 0;
};

class StateFilter {
 public:
  virtual ~StateFilter() = default;

  virtual const fusion_core::state::NodeSpec& spec() const = 0;
  virtual int exchangedDim() const = 0;

  // Sets the estimate to the spec's initial state at `stamp`; counters are kept.
  virtual void reset(double stamp) = 0;
  virtual bool addControl(double stamp, const fusion_core::state::Control& u) = 0;
  // Own reading; *send tells whether *out holds a contribution to broadcast.
  virtual fusion_core::state::ObservationOutcome observe(
      const fusion_core::state::SensorReading& reading, fusion_msgs::InformationContribution* out,
      bool* send) = 0;
  // now: the receiver's clock (ROS time), for the future-stamp test.
  virtual ReceiveOutcome receive(const fusion_msgs::InformationContribution& msg, double now) = 0;
  virtual void assimilate() = 0;
  virtual void advanceTo(double t) = 0;

  virtual fusion_core::state::CommonEstimate estimate() const = 0;
  virtual fusion_core::state::CommonEstimate predictedEstimate(double t) const = 0;
  virtual double lastUpdate() const = 0;
  virtual std::vector<std::string> stateNames() const = 0;
  virtual Eigen::VectorXd state() const = 0;
  virtual Eigen::MatrixXd covariance() const = 0;

  virtual const fusion_core::state::NodeStats& stats() const = 0;
  virtual std::uint32_t slots() const = 0;
  virtual std::vector<PeerAccount> peers() const = 0;
};

// Throws fusion_core::state::ConfigError (checkNodeSpec).
std::unique_ptr<StateFilter> makeStateFilter(const fusion_core::state::NodeSpec& spec);

// Covariance health of an estimate: finite, symmetric and positive definite.
bool covarianceHealthy(const Eigen::MatrixXd& P);

}  // namespace fusion_nodes
