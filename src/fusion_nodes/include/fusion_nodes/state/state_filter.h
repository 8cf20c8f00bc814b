#pragma once
// One state-fusion node's filter as the ROS adapters use it: a fusion_core::state
// LocalFilterNode chosen at run time by (exchanged layout, measurement model), behind an
// interface that speaks fusion_msgs::InformationContribution. It owns the mapping of peer
// names to the core's small integer ids and checks every received contribution's layout and
// shape before the core sees it.
//
// A new measurement model plugs in by adding a MeasurementModel value and one line in
// makeStateFilter (state_filter.cpp); the ROS side only needs a reading converter for it.

#include <fusion_core/state/fusion_node.h>
#include <fusion_core/state/observation_models.h>
#include <fusion_core/state/process_model.h>
#include <fusion_msgs/InformationContribution.h>

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fusion_nodes {

// What a node's own readings measure.
enum class MeasurementModel {
  kCompass,       // the lagged compass heading theta_c (thesis 3.81), z = [theta_c]
  kYaw,           // heading without lag (IMU), z = [theta]
  kPosition,      // z = [x, y]
  kPose,          // z = [x, y, theta] (the thesis's trilaterated beacons, a pose source)
  kOdometer,      // z = [x + x_e, y + y_e, theta] (dead-reckoned pose with position bias)
  kBeaconRanges,  // z = the four receiver-emitter ranges (2 receivers x 2 emitters)
};

// The exchanged state: appendix D variant A ("thesis_shared": every node carries and sends
// (x, y, theta, theta_c, x_e, y_e)) or variant B ("common": each node its own layout, only
// (x, y, theta) sent).
enum class ExchangedLayout { kThesisShared, kCommon };

// Throw std::invalid_argument naming the allowed values.
MeasurementModel parseMeasurementModel(const std::string& name);
ExchangedLayout parseExchangedLayout(const std::string& name);
const char* modelName(MeasurementModel model);
const char* layoutName(ExchangedLayout layout);
int measurementDim(MeasurementModel model);

struct FilterSpec {
  std::string name;  // the node's logical sensor, sent as the contributions' sender
  ExchangedLayout layout = ExchangedLayout::kThesisShared;
  MeasurementModel model = MeasurementModel::kPose;
  fusion_core::state::ProcessModelParameters process;
  fusion_core::state::NodeOptions options;
  // W entries by state name (x, y, theta, theta_c, x_e, y_e); states the layout lacks are
  // ignored.
  std::map<std::string, double> process_noise;
  std::vector<double> measurement_variance;  // diagonal of R, measurementDim(model) values
  fusion_core::state::BeaconGeometry beacon_geometry;      // kBeaconRanges only
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();  // x, y, theta
  Eigen::Matrix3d initial_covariance = Eigen::Matrix3d::Identity() * 1000.0;
  double augmented_variance = 1000.0;  // initial variance of theta_c, x_e, y_e
};

// Throws std::invalid_argument for an inconsistent spec (wrong R size, non-positive variances).
void checkFilterSpec(const FilterSpec& spec);

enum class ReceiveOutcome {
  kQueued,
  kOwn,           // our own contribution coming back over the topic
  kWrongLayout,   // another layout name or state dimension
  kMalformed,     // inconsistent sizes, non-finite values
  kTooManyPeers,  // more senders than fusion_core's kMaxNodes - 1
  kOverflow,      // the core's queue was full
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

  virtual const FilterSpec& spec() const = 0;
  virtual int exchangedDim() const = 0;

  // Sets the estimate to the spec's initial state at `stamp`; counters are kept.
  virtual void reset(double stamp) = 0;
  virtual bool addControl(double stamp, const fusion_core::state::Control& u) = 0;
  // Own reading; *send tells whether *out holds a contribution to broadcast.
  virtual fusion_core::state::ObservationOutcome observe(
      const fusion_core::state::SensorReading& reading, fusion_msgs::InformationContribution* out,
      bool* send) = 0;
  virtual ReceiveOutcome receive(const fusion_msgs::InformationContribution& msg) = 0;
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

// Throws std::invalid_argument (checkFilterSpec).
std::unique_ptr<StateFilter> makeStateFilter(const FilterSpec& spec);

// Covariance health of an estimate: finite, symmetric and positive definite.
bool covarianceHealthy(const Eigen::MatrixXd& P);

}  // namespace fusion_nodes
